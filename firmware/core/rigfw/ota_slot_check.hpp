#pragma once
// Checks the image an OTA slot holds, as the board does before it marks an image to test and
// before it boots one: the header (magic, version, CRC), the board, that the payload fits the
// slot, its SHA-256 over the flash, and the Ed25519 signature when the board has a key.
#include <stdint.h>

#include "righal/flash.hpp"
#include "righal/image_verifier.hpp"
#include "rigfw/ota_image.hpp"

namespace rigfw {

//! What checking (or staging) an image found; the numbers are stable (they cross the wire).
enum class OtaCheck : uint8_t {
  ok = 0,
  no_image = 1,          //!< the slot holds no image (wrong magic: erased, or foreign bytes)
  bad_header = 2,        //!< a header version we do not read, a damaged header, reserved bits set
  wrong_board = 3,       //!< an image for another board
  too_large = 4,         //!< the payload does not fit the slot
  size_mismatch = 5,     //!< the bytes received are not the header's size (truncated or too long)
  digest_mismatch = 6,   //!< the payload's SHA-256 is not the header's: corrupt
  signature_missing = 7, //!< the board has a key and the image is unsigned
  signature_bad = 8,     //!< the signature is not the board's key's
  downgrade = 9,         //!< older than the confirmed image (and not forced)
  flash_error = 10,      //!< the flash refused a read
};

//! The check's name, for messages ("unknown" for a number not in the list).
constexpr const char* ota_check_name(OtaCheck c) {
  switch (c) {
    case OtaCheck::ok: return "ok";
    case OtaCheck::no_image: return "no_image";
    case OtaCheck::bad_header: return "bad_header";
    case OtaCheck::wrong_board: return "wrong_board";
    case OtaCheck::too_large: return "too_large";
    case OtaCheck::size_mismatch: return "size_mismatch";
    case OtaCheck::digest_mismatch: return "digest_mismatch";
    case OtaCheck::signature_missing: return "signature_missing";
    case OtaCheck::signature_bad: return "signature_bad";
    case OtaCheck::downgrade: return "downgrade";
    case OtaCheck::flash_error: return "flash_error";
  }
  return "unknown";
}

//! Checks the image in the slot at `slot` (`slot_bytes` long) for `board`; `h` is its header
//! when the result is ok (or the decoded header of a failing one, from wrong_board on).
inline OtaCheck check_slot(righal::Flash& flash, uint32_t slot, uint32_t slot_bytes, OtaBoard board,
                           righal::ImageVerifier& verifier, OtaHeader& h) {
  uint8_t header[ota_header_bytes];
  if (flash.read(slot, header, ota_header_bytes) != righal::FlashResult::ok) return OtaCheck::flash_error;
  switch (decode_ota_header(header, h)) {
    case OtaHeaderStatus::ok: break;
    case OtaHeaderStatus::wrong_magic: return OtaCheck::no_image;
    default: return OtaCheck::bad_header;
  }
  if (h.board != board) return OtaCheck::wrong_board;
  if (h.payload_bytes > slot_bytes - ota_header_bytes) return OtaCheck::too_large;
  // the payload's digest, read back from the flash a block at a time
  Sha256 sha;
  uint8_t block[64];
  for (uint32_t at = 0; at < h.payload_bytes; at += sizeof(block)) {
    const uint32_t n = h.payload_bytes - at < sizeof(block) ? h.payload_bytes - at : uint32_t(sizeof(block));
    if (flash.read(slot + ota_header_bytes + at, block, n) != righal::FlashResult::ok) return OtaCheck::flash_error;
    sha.update(block, n);
  }
  uint8_t digest[sha256_digest_bytes];
  sha.finish(digest);
  for (uint32_t i = 0; i < sha256_digest_bytes; ++i)
    if (digest[i] != h.sha256[i]) return OtaCheck::digest_mismatch;
  if (verifier.has_key()) {
    if (!h.is_signed()) return OtaCheck::signature_missing;
    if (!verifier.verify(header, ota_signed_bytes, h.signature)) return OtaCheck::signature_bad;
  }
  return OtaCheck::ok;
}

//! The version in the slot's header, when the header decodes.
inline bool slot_version(righal::Flash& flash, uint32_t slot, OtaVersion& v) {
  uint8_t header[ota_header_bytes];
  OtaHeader h;
  if (flash.read(slot, header, ota_header_bytes) != righal::FlashResult::ok) return false;
  if (decode_ota_header(header, h) != OtaHeaderStatus::ok) return false;
  v = h.version;
  return true;
}

} // namespace rigfw
