#pragma once
// hal: a board's non-volatile memory, NOR-flash semantics: erasing sets a whole row or page to
// 0xFF, writing can only clear bits of erased bytes. A joint board keeps its joint ID, encoder
// offsets and controller parameters there (paper section 2.2).
#include <stdint.h>

namespace righal {

//! The outcome of a flash operation; the numbers are stable (they cross the wire in replies).
enum class FlashResult : uint8_t {
  ok = 0,
  out_of_range = 1, //!< the span does not lie inside the memory
  misaligned = 2,   //!< an erase not on an erase-unit boundary, or a write not on the write granule
  failed = 3,       //!< the device reported an error (or a verify failed)
};

class Flash {
 public:
  virtual uint32_t size() = 0;        //!< bytes of the region the board may use
  virtual uint32_t erase_unit() = 0;  //!< bytes one erase clears (a row or page)
  virtual uint32_t write_unit() = 0;  //!< offsets and sizes of writes are multiples of this
  //! Sets the erase unit starting at `offset` (a multiple of erase_unit()) to 0xFF.
  virtual FlashResult erase(uint32_t offset) = 0;
  //! Programs `size` bytes at `offset`, which must have been erased.
  virtual FlashResult write(uint32_t offset, const uint8_t* data, uint32_t size) = 0;
  //! Reads `size` bytes at `offset`.
  virtual FlashResult read(uint32_t offset, uint8_t* data, uint32_t size) = 0;

 protected:
  ~Flash() = default;
};

} // namespace righal
