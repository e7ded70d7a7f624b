#pragma once
// hal: a sensor the board polls (an IMU, a pose measurement): the latest sample, or false when
// the sensor did not answer. One interface for every polled sensor; each names its sample type.

namespace righal {

template <class Sample>
class SampleSource {
 public:
  //! The latest sample; false when none is available.
  virtual bool read(Sample& sample) = 0;

 protected:
  ~SampleSource() = default;
};

} // namespace righal
