#pragma once
// ota-push's journal (rig.ota-journal/1): the run's image and flags, and each target's stage,
// written whole (to a temporary file, then renamed) at every change of stage, so a run cut short
// (the host's power, a kill, Ctrl-C) is taken up by `ota-push --resume` where it was. The boards
// themselves say where their transfers are; the journal says which boards, which image, and
// which of them had finished. A run that reaches its end removes it, whatever the boards' results.
#include <string>
#include <vector>

namespace rig::ota {

struct JournalTarget {
  std::string name;             //!< the board, "leg1.joint2"
  std::string stage = "pending"; //!< pending, checking, sending, fetching, rebooting, self-test, reverting, done, failed
};

struct UpdateJournal {
  std::string image;   //!< the image file as given
  std::string sha256;  //!< of the whole image file (a resume refuses another one)
  std::string version; //!< the image's version
  std::string via = "bus";
  bool force = false;
  bool no_confirm = false;
  std::vector<JournalTarget> targets;
  //! True when every target has ended well (nothing left to resume).
  [[nodiscard]] bool finished() const;
};

//! Reads a journal (66 when missing, 65 at file:line:col when it is not one).
UpdateJournal read_journal(const std::string& path);
//! Writes it whole, replacing the file at once (74 when it cannot).
void write_journal(const std::string& path, const UpdateJournal& journal);

} // namespace rig::ota
