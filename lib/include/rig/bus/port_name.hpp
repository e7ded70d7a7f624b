#pragma once
// How a user names a board's port: a path, `tcp:HOST:PORT`, USB `VID:PID[:SERIAL]`, or `auto`
// (the one USB serial board attached); resolved to a path through sysfs.
#include <memory>
#include <string>
#include <vector>

#include "rig/bus/transport.hpp"

namespace rig::bus {

//! Where sysfs and the device nodes are (a test points them at a fake tree).
struct DeviceRoots {
  std::string sys = "/sys";
  std::string dev = "/dev";
};

//! A serial device on USB, as sysfs describes it.
struct UsbSerial {
  std::string node;    //!< the device node, e.g. /dev/ttyACM0
  std::string vid;     //!< idVendor, four lowercase hex digits
  std::string pid;     //!< idProduct
  std::string serial;  //!< the device's serial number string; "" when it has none
  std::string product; //!< the product string; "" when none
};

//! Every tty under `roots.sys`/class/tty whose device is on USB, by node name.
std::vector<UsbSerial> usb_serial_devices(const DeviceRoots& roots);

//! The device node of the one USB serial device matching `VID:PID[:SERIAL]` (hex, any case);
//! none: 66; several: 1, listing them.
std::string find_usb_serial(const std::string& spec, const DeviceRoots& roots);

//! The device node of the one USB serial device attached; none: 66; several: 1, listing them.
std::string find_only_usb_serial(const DeviceRoots& roots);

//! True when `name` is `VID:PID` or `VID:PID:SERIAL` with four hex digits each.
bool is_usb_spec(const std::string& name);

//! Opens the port `name` names (see above); TCP connects within `timeout`.
std::unique_ptr<Transport> open_port(const std::string& name, const SerialSettings& settings, Millis timeout,
                                     const DeviceRoots& roots = {});

//! The same, waiting up to `wait_s` for the port to appear (a board that is booting, an emulator
//! starting) or, for TCP, to listen.
std::unique_ptr<Transport> open_port_waiting(const std::string& name, const SerialSettings& settings, Millis timeout, double wait_s);

} // namespace rig::bus
