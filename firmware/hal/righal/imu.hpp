#pragma once
// hal: an inertial measurement unit (MPU-9250 over I2C on the Airsat board).
#include "righal/sample_source.hpp"

namespace righal {

template <class S>
struct ImuSample {
  S gyro_rad_s[3] = {};   //!< angular rate, body frame
  S accel_m_s2[3] = {};   //!< specific force, body frame (+g along z at rest)
};

//! read(): the latest sample; false when the sensor did not answer.
template <class S>
using Imu = SampleSource<ImuSample<S>>;

} // namespace righal
