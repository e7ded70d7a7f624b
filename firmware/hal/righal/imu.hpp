#pragma once
// hal: an inertial measurement unit (MPU-9250 over I2C on the Airsat board).

namespace righal {

template <class S>
struct ImuSample {
  S gyro_rad_s[3] = {};   //!< angular rate, body frame
  S accel_m_s2[3] = {};   //!< specific force, body frame (+g along z at rest)
};

template <class S>
class Imu {
 public:
  //! The latest sample; false when the sensor did not answer.
  virtual bool read(ImuSample<S>& sample) = 0;

 protected:
  ~Imu() = default;
};

} // namespace righal
