// Port names resolved: a USB serial device is found through sysfs (class/tty/<node>/device
// leads to the USB interface, whose parent USB device holds idVendor, idProduct and serial).
#include "rig/bus/port_name.hpp"

#include <algorithm>
#include <chrono>
#include <thread>
#include <cctype>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "rig/io/error.hpp"

namespace rig::bus {

namespace fs = std::filesystem;

namespace {

// a sysfs attribute's first line, "" when absent
std::string attribute(const fs::path& dir, const char* name) {
  std::ifstream in(dir / name);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool is_hex4(const std::string& s) {
  return s.size() == 4 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isxdigit(c) != 0; });
}

// the USB device above a tty's device: the first directory upwards that has an idVendor
std::optional<fs::path> usb_device_of(const fs::path& device_link) {
  std::error_code ec;
  fs::path dir = fs::canonical(device_link, ec);
  if (ec) return std::nullopt;
  for (int up = 0; up < 4 && !dir.empty() && dir != dir.root_path(); ++up, dir = dir.parent_path())
    if (fs::exists(dir / "idVendor", ec)) return dir;
  return std::nullopt;
}

std::string listing(const std::vector<UsbSerial>& devices) {
  std::string s;
  for (const auto& d : devices)
    s += fmt::format("{}{} ({}:{}{}{})", s.empty() ? "" : ", ", d.node, d.vid, d.pid, d.serial.empty() ? "" : ":", d.serial);
  return s;
}

} // namespace

bool is_usb_spec(const std::string& name) {
  const auto a = name.find(':');
  if (a == std::string::npos) return false;
  const auto b = name.find(':', a + 1);
  const std::string pid = name.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
  return is_hex4(name.substr(0, a)) && is_hex4(pid) && (b == std::string::npos || b + 1 < name.size());
}

std::vector<UsbSerial> usb_serial_devices(const DeviceRoots& roots) {
  std::vector<UsbSerial> found;
  std::error_code ec;
  const fs::path ttys = fs::path(roots.sys) / "class" / "tty";
  for (const auto& entry : fs::directory_iterator(ttys, ec)) {
    const auto usb = usb_device_of(entry.path() / "device");
    if (!usb) continue;
    found.push_back({(fs::path(roots.dev) / entry.path().filename()).string(), lower(attribute(*usb, "idVendor")),
                     lower(attribute(*usb, "idProduct")), attribute(*usb, "serial"), attribute(*usb, "product")});
  }
  std::sort(found.begin(), found.end(), [](const UsbSerial& a, const UsbSerial& b) { return a.node < b.node; });
  return found;
}

std::string find_usb_serial(const std::string& spec, const DeviceRoots& roots) {
  const auto a = spec.find(':');
  const auto b = spec.find(':', a + 1);
  const std::string vid = lower(spec.substr(0, a));
  const std::string pid = lower(spec.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1));
  const std::string serial = b == std::string::npos ? "" : spec.substr(b + 1);
  std::vector<UsbSerial> matches;
  for (auto& d : usb_serial_devices(roots))
    if (d.vid == vid && d.pid == pid && (serial.empty() || d.serial == serial)) matches.push_back(std::move(d));
  if (matches.empty()) throw Error(Exit::no_input, fmt::format("{}: no USB serial device with that id is attached", spec));
  if (matches.size() > 1)
    fail_operation(fmt::format("{}: {} devices match ({}); name one by VID:PID:SERIAL or by path", spec, matches.size(), listing(matches)));
  return matches.front().node;
}

std::string find_only_usb_serial(const DeviceRoots& roots) {
  const auto devices = usb_serial_devices(roots);
  if (devices.empty()) throw Error(Exit::no_input, "auto: no USB serial board is attached; name the port with -p");
  if (devices.size() > 1)
    fail_operation(fmt::format("auto: {} USB serial boards are attached ({}); name one with -p", devices.size(), listing(devices)));
  return devices.front().node;
}

std::unique_ptr<Transport> open_port(const std::string& name, const SerialSettings& settings, Millis timeout, const DeviceRoots& roots) {
  // tcp:HOST:PORT, the port after the last colon (a host may be an IPv6 address)
  if (name.rfind("tcp:", 0) == 0) {
    const std::string rest = name.substr(4);
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size())
      fail_usage(fmt::format("{}: a TCP port is named tcp:HOST:PORT", name));
    return open_tcp(rest.substr(0, colon), rest.substr(colon + 1), timeout);
  }
  if (name == "auto") return open_serial(find_only_usb_serial(roots), settings);
  if (is_usb_spec(name)) return open_serial(find_usb_serial(name, roots), settings);
  return open_serial(name, settings);
}

std::unique_ptr<Transport> open_port_waiting(const std::string& name, const SerialSettings& settings, Millis timeout, double wait_s) {
  using Clock = std::chrono::steady_clock;
  const auto give_up = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait_s));
  for (;;) {
    try {
      return open_port(name, settings, timeout);
    } catch (const Error& e) {
      const bool absent = e.code() == Exit::no_input || (name.rfind("tcp:", 0) == 0 && e.code() == Exit::io);
      if (!absent || Clock::now() >= give_up) throw;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

} // namespace rig::bus
