// The board's fetch of an image over WiFi (rigfw/ota_fetch.hpp) from ota-push's image server
// (rig/ota/image_server.hpp) over loopback TCP (righost/host_tcp_client.hpp), in the board's
// emulated time: ranges of 4 KiB into the secondary slot, then the finish. The connection cut
// halfway through every range in turn: the board asks again from its own offset, and the server
// sends no more than the image and one range per cut. A server that answers another range, or
// not at all, fails the fetch. CI.
#include "ota_board.hpp"

#include "rig/ota/image_server.hpp"
#include "rigfw/ota_fetch.hpp"
#include "righost/host_tcp_client.hpp"

namespace {

struct Clock final : righal::Clock {
  std::uint32_t us = 0;
  std::uint32_t now_us() override { return us; }
  std::uint32_t now_ms() override { return us / 1000; }
};

rigfw::OtaFetchRequest request_for(const rig::ota::ImageServer& server, std::size_t image_bytes) {
  rigfw::OtaFetchRequest r;
  r.ip[0] = 127, r.ip[3] = 1;
  r.port = server.port();
  r.image_bytes = static_cast<std::uint32_t>(image_bytes);
  r.path_len = static_cast<std::uint8_t>(server.path().size());
  std::memcpy(r.path, server.path().data(), server.path().size());
  return r;
}

// a board fetching `image` from `server`, stepped 100 us at a time (its flash stalls included)
// until the fetch ends; its report and the emulated time taken
std::pair<rigfw::OtaFetchReport, double> fetch(ota_test::Board& b, const rig::ota::ImageServer& server, std::size_t image_bytes) {
  Clock clock;
  righost::HostTcpClient wifi(clock);
  rigfw::OtaTransfer ota(b.layout);
  rigfw::OtaFetch f;
  REQUIRE(f.start(request_for(server, image_bytes), ota, b.flash) == rigfw::OtaStageStatus::ok);
  std::uint64_t stall_seen = b.flash.stalled_us;
  while (f.report().state == rigfw::OtaFetchState::connecting || f.report().state == rigfw::OtaFetchState::fetching) {
    REQUIRE(clock.us < 600'000'000u);
    f.poll(wifi, ota, b.flash, rigfw::OtaBoard::joint, b.verifier, clock.now_ms(), false);
    // the CPU stalls while the flash works
    clock.us += 100 + static_cast<std::uint32_t>(b.flash.stalled_us - stall_seen);
    stall_seen = b.flash.stalled_us;
  }
  return {f.report(), clock.us * 1e-6};
}

} // namespace

TEST_CASE("ota fetch: the image in ranges over loopback TCP, staged and marked to test") {
  const auto image = ota_test::image_of(23000, {1, 4, 0}, 7);
  ota_test::Board b(ota_test::image_of(20000, {1, 3, 0}, 1));
  rig::ota::ImageServer server(image, "/joint-1.4.0.rigimg", {});
  const auto [report, seconds] = fetch(b, server, image.size());
  CHECK(report.state == rigfw::OtaFetchState::finished);
  CHECK(report.http_status == 206);
  CHECK(report.cuts == 0);
  CHECK(report.body_bytes == image.size());
  CHECK(server.body_bytes() == image.size());
  CHECK(server.ranges() == (image.size() + 4095) / 4096);
  CHECK(b.phase() == rigfw::BootPhase::test_pending);
  const rigfw::BootResult r = rigfw::boot(b.flash, b.layout, rigfw::OtaBoard::joint, b.verifier);
  CHECK(r.outcome == rigfw::BootOutcome::run_trial);
  CHECK(b.primary_holds(image));
  MESSAGE("ota fetch: " << image.size() << " bytes in " << seconds << " s of the board's time (" << image.size() / seconds / 1000 << " kB/s)");
}

TEST_CASE("ota fetch: the connection cut halfway through every range in turn resumes from the board's offset") {
  const auto image = ota_test::image_of(23000, {1, 4, 0}, 8);
  const std::uint64_t ranges = (image.size() + 4095) / 4096;
  for (std::uint64_t cut = 0; cut < ranges; ++cut) {
    CAPTURE(cut);
    ota_test::Board b(ota_test::image_of(20000, {1, 3, 0}, 1));
    rig::ota::ImageServer server(image, "/i.rigimg", {"127.0.0.1", 0, cut});
    const auto [report, seconds] = fetch(b, server, image.size());
    CHECK(report.state == rigfw::OtaFetchState::finished);
    CHECK(report.cuts == 1);
    CHECK(server.connections() == 2);
    // what the server sent: the image, and no more than one range for the cut
    CHECK(server.body_bytes() <= image.size() + 4096);
    CHECK(report.body_bytes == image.size());
    CHECK(rigfw::boot(b.flash, b.layout, rigfw::OtaBoard::joint, b.verifier).outcome == rigfw::BootOutcome::run_trial);
    CHECK(b.primary_holds(image));
  }
  MESSAGE("ota fetch: a cut in each of the image's " << ranges << " ranges, each resumed");
}

TEST_CASE("ota fetch: a wrong path, or a server that is not there, fails or keeps trying; nothing is marked") {
  const auto image = ota_test::image_of(9000, {1, 4, 0}, 9);
  ota_test::Board b(ota_test::image_of(5000, {1, 3, 0}, 1));
  rig::ota::ImageServer server(image, "/right.rigimg", {});
  Clock clock;
  righost::HostTcpClient wifi(clock);
  rigfw::OtaTransfer ota(b.layout);
  rigfw::OtaFetch f;
  auto r = request_for(server, image.size());
  std::memcpy(r.path, "/wrong.rigimg", 13);
  r.path_len = 13;
  REQUIRE(f.start(r, ota, b.flash) == rigfw::OtaStageStatus::ok);
  for (int k = 0; k < 1000 && f.report().state != rigfw::OtaFetchState::failed; ++k, clock.us += 1000)
    f.poll(wifi, ota, b.flash, rigfw::OtaBoard::joint, b.verifier, clock.now_ms(), false);
  CHECK(f.report().state == rigfw::OtaFetchState::failed);
  CHECK(f.report().http_status == 404);
  CHECK(b.phase() == rigfw::BootPhase::idle);
  // no server on the port: connections refused, each a cut, tried again every 100 ms
  rigfw::OtaFetch g;
  auto nobody = request_for(server, image.size());
  nobody.port = 1; // nothing listens there
  REQUIRE(g.start(nobody, ota, b.flash) == rigfw::OtaStageStatus::ok);
  for (int k = 0; k < 1000; ++k, clock.us += 1000) g.poll(wifi, ota, b.flash, rigfw::OtaBoard::joint, b.verifier, clock.now_ms(), false);
  CHECK(g.report().state == rigfw::OtaFetchState::connecting);
  CHECK(g.report().cuts >= 9);
  // ... until 50 in a row have failed: no server
  for (int k = 0; k < 10000 && g.report().state == rigfw::OtaFetchState::connecting; ++k, clock.us += 1000)
    g.poll(wifi, ota, b.flash, rigfw::OtaBoard::joint, b.verifier, clock.now_ms(), false);
  CHECK(g.report().state == rigfw::OtaFetchState::failed);
  CHECK(g.report().status == rigfw::OtaStageStatus::no_server);
  CHECK(g.report().cuts == rigfw::OtaFetch::max_failed_connects);
  CHECK(b.phase() == rigfw::BootPhase::idle);
}

TEST_CASE("ota fetch: a board that goes READY or RUNNING ends its fetch (busy), writing no more flash") {
  const auto image = ota_test::image_of(23000, {1, 4, 0}, 10);
  ota_test::Board b(ota_test::image_of(5000, {1, 3, 0}, 1));
  rig::ota::ImageServer server(image, "/i.rigimg", {});
  Clock clock;
  righost::HostTcpClient wifi(clock);
  rigfw::OtaTransfer ota(b.layout);
  rigfw::OtaFetch f;
  REQUIRE(f.start(request_for(server, image.size()), ota, b.flash) == rigfw::OtaStageStatus::ok);
  for (int k = 0; k < 100000 && ota.stager().next_offset() < 5000; ++k, clock.us += 100)
    f.poll(wifi, ota, b.flash, rigfw::OtaBoard::joint, b.verifier, clock.now_ms(), false);
  REQUIRE(ota.stager().next_offset() >= 5000);
  const std::uint64_t writes = b.flash.writes;
  f.poll(wifi, ota, b.flash, rigfw::OtaBoard::joint, b.verifier, clock.now_ms(), true);
  CHECK(f.report().state == rigfw::OtaFetchState::failed);
  CHECK(f.report().status == rigfw::OtaStageStatus::busy);
  for (int k = 0; k < 100; ++k, clock.us += 1000) f.poll(wifi, ota, b.flash, rigfw::OtaBoard::joint, b.verifier, clock.now_ms(), false);
  CHECK(b.flash.writes == writes);
  CHECK(b.phase() == rigfw::BootPhase::idle);
}
