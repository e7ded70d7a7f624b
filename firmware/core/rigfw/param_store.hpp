#pragma once
// A board's parameters as described data (paper section 2.2: a joint board keeps its ID, encoder
// offsets and controller parameters in flash). A description (ParamLayout: a layout number and
// each parameter's name, default, limits and access) drives everything: the values in RAM, the
// bus's get and set (index = place in the description), and the flash image. Every value is an
// IEEE-754 binary32 (an ID or a count is a small whole number, exact in it).
// Flash: two pages, each a rigfw record (rigfw/stored_record.hpp: magic, layout, size, CRC,
// written CRC last) holding a generation count and the values. A save writes the page that does
// not hold the newest copy, with the next generation, so a save cut short by a power loss leaves
// the newest intact copy as it was; a load takes the intact copy of the higher generation
// (serial-number order, RFC 1982). The scheme is MCUboot's (two slots, the old one kept until the
// new one is whole), for a few hundred bytes. A load may also migrate the copy of a previous layout:
// each parameter of the new description takes the old value of the same name, when the old
// layout had it and the value lies within the new limits, and its default otherwise.
#include <stddef.h>
#include <stdint.h>

#include "rigfw/message_ids.hpp"
#include "rigfw/stored_record.hpp"
#include "righal/flash.hpp"

namespace rigfw {

enum class ParamAccess : uint8_t { read_write = 0, read_only = 1 };

//! One parameter of a description.
struct ParamSpec {
  const char* name;
  float default_value;
  float min;
  float max;
  ParamAccess access = ParamAccess::read_write;
};

//! A description: the layout number (raised with every change to the list) and the parameters.
template <size_t N>
struct ParamLayout {
  uint16_t layout;
  ParamSpec params[N];
};

//! What a page holds.
template <size_t N>
struct ParamImage {
  uint32_t generation = 0;
  float values[N] = {};
};

//! Where load() took the values from.
enum class ParamSource : uint8_t {
  flash = 0,    //!< the newest intact copy of this layout
  migrated = 1, //!< the newest intact copy of the previous layout, migrated (save it to keep it)
  defaults = 2, //!< no intact copy: the description's defaults
};

namespace detail {
constexpr bool same_name(const char* a, const char* b) {
  for (; *a != '\0' && *a == *b; ++a, ++b) {
  }
  return *a == *b;
}
// the newer intact image of the two pages (page 0 or 1), or -1
template <size_t N>
int newest_page(righal::Flash& flash, const uint32_t (&pages)[2], uint16_t layout, ParamImage<N> (&images)[2]) {
  bool ok[2];
  for (int p = 0; p < 2; ++p) ok[p] = load_record(flash, pages[p], layout, images[p]) == RecordStatus::ok;
  if (ok[0] && ok[1]) return static_cast<int32_t>(images[1].generation - images[0].generation) > 0 ? 1 : 0;
  if (ok[0]) return 0;
  if (ok[1]) return 1;
  return -1;
}
} // namespace detail

//! True when every default lies within its limits and no name is used twice (a generated
//! description checks itself with it: cmake/ParamLayout.cmake).
template <size_t N>
constexpr bool layout_consistent(const ParamLayout<N>& layout) {
  for (size_t k = 0; k < N; ++k) {
    const ParamSpec& p = layout.params[k];
    if (!(p.min <= p.default_value && p.default_value <= p.max)) return false;
    for (size_t j = 0; j < k; ++j)
      if (detail::same_name(layout.params[j].name, p.name)) return false;
  }
  return true;
}

template <size_t N>
class ParamStore {
 public:
  //! The store of `layout` in the flash pages at `page_a` and `page_b` (each at an erase-unit
  //! boundary, with room for one record of a ParamImage<N>); starts at the defaults.
  ParamStore(const ParamLayout<N>& layout, uint32_t page_a, uint32_t page_b) : layout_(layout), pages_{page_a, page_b} {
    set_defaults();
  }

  void set_defaults() {
    for (size_t k = 0; k < N; ++k) image_.values[k] = layout_.params[k].default_value;
  }

  //! Loads the newest intact copy of this layout; else, with `previous`, migrates the newest of
  //! that one; else the defaults.
  ParamSource load(righal::Flash& flash) {
    ParamImage<N> images[2];
    const int p = detail::newest_page(flash, pages_, layout_.layout, images);
    if (p < 0) {
      set_defaults();
      current_ = -1;
      return ParamSource::defaults;
    }
    image_ = images[p];
    current_ = p;
    return ParamSource::flash;
  }

  template <size_t M>
  ParamSource load(righal::Flash& flash, const ParamLayout<M>& previous) {
    const ParamSource s = load(flash);
    if (s != ParamSource::defaults) return s;
    ParamImage<M> old[2];
    const int p = detail::newest_page(flash, pages_, previous.layout, old);
    if (p < 0) return s;
    // each parameter by name: the old value if the old layout had it and it is within the new limits
    for (size_t k = 0; k < N; ++k) {
      const ParamSpec& spec = layout_.params[k];
      image_.values[k] = spec.default_value;
      for (size_t j = 0; j < M; ++j)
        if (detail::same_name(previous.params[j].name, spec.name) && old[p].values[j] >= spec.min && old[p].values[j] <= spec.max)
          image_.values[k] = old[p].values[j];
    }
    image_.generation = old[p].generation;
    current_ = p;
    return ParamSource::migrated;
  }

  //! Writes the values to the page that does not hold the newest copy, as the next generation.
  righal::FlashResult save(righal::Flash& flash) {
    const int target = current_ == 0 ? 1 : 0;
    ParamImage<N> next = image_;
    next.generation = image_.generation + 1;
    const righal::FlashResult r = store_record(flash, pages_[target], layout_.layout, next);
    if (r != righal::FlashResult::ok) return r;
    image_ = next;
    current_ = target;
    return r;
  }

  //! Sets parameter `index` (the bus's param_set): none, or the fault refusing it.
  Fault set(uint16_t index, float value) {
    if (index < N && layout_.params[index].access == ParamAccess::read_only) return Fault::read_only;
    return assign(index, value);
  }

  //! Sets parameter `index` whatever its access, within its limits: the board's own writes (its
  //! identity, a calibration, a migration). none, or the fault refusing it.
  Fault assign(uint16_t index, float value) {
    if (index >= N) return Fault::unknown_parameter;
    const ParamSpec& spec = layout_.params[index];
    if (!(value >= spec.min && value <= spec.max)) return Fault::out_of_range; // NaN too
    image_.values[index] = value;
    return Fault::none;
  }

  //! The value of parameter `index`; false past the end.
  bool get(uint16_t index, float& value) const {
    if (index >= N) return false;
    value = image_.values[index];
    return true;
  }

  //! The value of parameter `index`, 0 past the end.
  [[nodiscard]] float value(uint16_t index) const { return index < N ? image_.values[index] : 0.0f; }

  //! The index of the parameter named `name`, or -1.
  [[nodiscard]] int find(const char* name) const {
    for (size_t k = 0; k < N; ++k)
      if (detail::same_name(layout_.params[k].name, name)) return static_cast<int>(k);
    return -1;
  }

  [[nodiscard]] const ParamLayout<N>& layout() const { return layout_; }
  [[nodiscard]] uint32_t generation() const { return image_.generation; }
  static constexpr size_t count = N;

 private:
  const ParamLayout<N>& layout_;
  uint32_t pages_[2];
  ParamImage<N> image_;
  int current_ = -1; // the page holding the newest copy, -1 for none
};

} // namespace rigfw
