// The OTA image header (rigfw/ota_image.hpp) as the board decodes it, and the host's whole-image
// check (rig/ota/image_file.hpp) as ota-push runs it. The first input byte chooses what the
// harness repairs before the check, so the fuzzer gets past the CRC and the digest to the checks
// behind them: bit 0 the payload's SHA-256, bit 1 the header's CRC, bit 2 checks with a key.
// Invariants: a header that decodes re-encodes to its own 256 bytes; the host accepts an image
// only if the board's decoder does, with the same fields, a known board, the payload's size and
// digest; a refusal is a data error (65) and nothing else.
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "rig/io/error.hpp"
#include "rig/ota/image_file.hpp"
#include "rigfw/ota_image.hpp"
#include "rigfw/sha256.hpp"

namespace {

bool same_header(const rigfw::OtaHeader& a, const rigfw::OtaHeader& b) {
  return a.board == b.board && a.flags == b.flags && a.version == b.version && a.payload_bytes == b.payload_bytes &&
         std::memcmp(a.sha256, b.sha256, sizeof a.sha256) == 0 && std::memcmp(a.signature, b.signature, sizeof a.signature) == 0;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t n) {
  if (n == 0) return 0;
  const std::uint8_t repair = data[0];
  std::vector<std::uint8_t> image(data + 1, data + n);

  // the harness's repairs: the digest, then the CRC over the header with it
  using namespace rigfw;
  if (image.size() >= ota_header_bytes) {
    if (repair & 1) {
      Sha256 sha;
      sha.update(image.data() + ota_header_bytes, image.size() - ota_header_bytes);
      sha.finish(image.data() + ota_field::sha256);
    }
    if (repair & 2) detail::put_le(image.data() + ota_crc_offset, ota_crc32(image.data(), ota_crc_offset), 4);
  }

  // the board's decoder, on the first 256 bytes (zeros past a short input's end)
  std::uint8_t header[ota_header_bytes] = {};
  if (!image.empty()) std::memcpy(header, image.data(), image.size() < ota_header_bytes ? image.size() : ota_header_bytes);
  OtaHeader h;
  const OtaHeaderStatus status = decode_ota_header(header, h);
  if (status == OtaHeaderStatus::ok) {
    std::uint8_t again[ota_header_bytes];
    encode_ota_header(h, again);
    FUZZ_CHECK(std::memcmp(again, header, ota_header_bytes) == 0);
  }

  // the host's check: accepted only what the board accepts, and then everything it promises
  std::optional<rig::ota::PublicKey> key;
  if (repair & 4) {
    rig::ota::PublicKey k{};
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(0x5a + 7 * i);
    key = k;
  }
  try {
    const rig::ota::ImageCheck c = rig::ota::check_image(image, "fuzz.img", key);
    FUZZ_CHECK(image.size() >= ota_header_bytes && status == OtaHeaderStatus::ok && same_header(c.header, h));
    FUZZ_CHECK(!rig::ota::board_name(h.board).empty());
    FUZZ_CHECK(h.payload_bytes == image.size() - ota_header_bytes);
    Sha256 sha;
    std::uint8_t digest[sha256_digest_bytes];
    sha.update(image.data() + ota_header_bytes, image.size() - ota_header_bytes);
    sha.finish(digest);
    FUZZ_CHECK(std::memcmp(digest, h.sha256, sizeof digest) == 0);
    FUZZ_CHECK(c.signature_checked == key.has_value());
  } catch (const rig::Error& e) {
    FUZZ_CHECK(e.code() == rig::Exit::data);
  }
  return 0;
}
