#pragma once
// hal: a non-rigid joint's two reed end switches (Littelfuse 59025, paper section 2.2), one at
// each end of the link's travel, closed by a magnet before the link would hit the vehicle.

namespace righal {

//! Which switches are closed.
struct EndSwitchReading {
  bool low = false;  //!< at the end of travel in the negative direction
  bool high = false; //!< at the end of travel in the positive direction
};

class EndSwitches {
 public:
  virtual EndSwitchReading read() = 0;

 protected:
  ~EndSwitches() = default;
};

} // namespace righal
