#pragma once
// The jobs of ota-push (man ota-push): the image subcommands pack, inspect and keygen; the update
// of boards over their bus (rig/ota/update_job.cpp), and status, confirm and rollback.
#include <string>
#include <vector>

#include "rig/bus/transport.hpp"
#include "rig/io/streams.hpp"

namespace rig::ota {

struct PackOptions {
  std::string firmware;  //!< the raw binary (objcopy -O binary of the app linked for the slot)
  std::string board = "joint";
  std::string version;   //!< MAJOR.MINOR.PATCH
  std::string key;       //!< secret key file; empty: unsigned
  std::string output;    //!< the image file ("-": stdout)
};
//! Writes the image; 0, or throws rig::Error.
int ota_push_pack(const PackOptions& options, const io::Streams& streams);

struct InspectOptions {
  std::string image;
  std::string key;  //!< public (or secret) key file: the signature is required and checked
  bool json = false;
};
//! Prints the header of a verified image; 0, or throws rig::Error (65 at file:offset).
int ota_push_inspect(const InspectOptions& options, const io::Streams& streams);

struct KeygenOptions {
  std::string output; //!< the secret key file; the public key goes to OUTPUT.pub
};
//! Writes a fresh Ed25519 key pair; 0, or throws rig::Error.
int ota_push_keygen(const KeygenOptions& options, const io::Streams& streams);

//! The port to the robot's main board and the link's patience, for every board command.
struct RobotLink {
  std::string port = "auto";  //!< -p: a path, tcp:HOST:PORT, VID:PID[:SERIAL] or auto
  bus::SerialSettings serial; //!< --baud
  double timeout_s = 0.2;     //!< an attempt's wait for its answer (a leg board's is routed, and a flash write stalls it)
  int attempts = 5;           //!< per request
  double wait_port_s = 0;     //!< wait this long for the port to appear
  std::vector<std::string> targets; //!< board names or patterns
  bool json = false;
};

struct UpdateJobOptions {
  RobotLink link;
  std::string image;
  std::string key;             //!< require a signature by this public key (checked before anything is sent)
  std::string via = "bus";       //!< bus, or wifi (the boards fetch from our image server)
  std::string http_listen = "127.0.0.1:0"; //!< --http-listen ADDR[:PORT]: where the image server listens (wifi)
  std::string http_address;    //!< --http-address IP: the server's address as the boards reach it (default: the listen address)
  bool no_confirm = false;
  bool force = false;
  bool resume = false;
  std::string journal = "ota-push.journal";
  double boot_wait_s = 60;     //!< for a board to come back after its reboot
  bool progress = false;       //!< bars on stderr (a terminal)
};
//! Updates the targets; 0 when all are updated (or already were), 1 when one failed; throws
//! rig::Error for usage (2), a bad image (65), a missing one (66), I/O (74), before any board is asked.
int ota_push_update(const UpdateJobOptions& options, const io::Streams& streams);

struct RollbackOptions {
  RobotLink link;
  double boot_wait_s = 60;
  bool progress = false;
  bool force = false; //!< also to a kept image newer than the running one (a reverted update's)
};
//! Rolls each target back to the image its secondary slot kept (on trial at a reboot, confirmed
//! by its self-test); 0, or 1 when one failed.
int ota_push_rollback(const RollbackOptions& options, const io::Streams& streams);

//! Lists each target's boot phase, both slots' versions and its self-test; 0, or 1 when a board
//! did not answer.
int ota_push_status(const RobotLink& options, const io::Streams& streams);
//! Restarts each target (its bootloader carries an update on: swaps in a staged image, reverts
//! one on trial that was not confirmed), then lists its status once it is back, within
//! `boot_wait_s`; 0, or 1 when a board did not come back.
int ota_push_reboot(const RobotLink& options, double boot_wait_s, const io::Streams& streams);
//! Confirms the image each target has on trial; 0, or 1 when one was not on trial or did not answer.
int ota_push_confirm(const RobotLink& options, const io::Streams& streams);

} // namespace rig::ota
