// Provenance (streams.hpp): the line a program's outputs carry (in the suite, CI).
#include <doctest/doctest.h>

#include <string>

#include "rig/io/streams.hpp"
#include "rig/version.hpp"

namespace io = rig::io;

TEST_CASE("provenance quotes what a shell would need quoted") {
  const char* args[] = {"prog", "sine", "--a1", "0.1", "two words", "it's"};
  CHECK(io::Provenance::of("prog", 6, const_cast<char**>(args)).comment() ==
        "# prog " + std::string(rig::version) + " sine --a1 0.1 'two words' 'it'\\''s'");
}

TEST_CASE("provenance: text without the comment mark, as JSON documents carry it") {
  const io::Provenance p{"lqi-gains", {"design", "airsat-lqi"}};
  CHECK(p.text() == "lqi-gains " + std::string(rig::version) + " design airsat-lqi");
  CHECK(p.comment() == "# " + p.text());
}
