#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/output_file.hpp"
#include "support/scratch_dir.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
namespace fs = std::filesystem;

namespace {
std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}
}  // namespace

TEST_CASE("atomic output: all or nothing", "[output]") {
  const fs::path dir = dutycycle::test::scratch_dir("dutycycle-test-output");
  const fs::path target = dir / "table.tsv";
  std::ofstream(target) << "old";

  {
    AtomicOutputFile file(target.string());
    file.write(std::string(200000, 'x'));  // past the internal buffer: really on disk
    CHECK(slurp(target) == "old");         // the target is untouched until commit
    // destroyed without commit: as if the run failed
  }
  CHECK(slurp(target) == "old");
  CHECK(entries(dir) == 1);  // no temporary file left behind

  write_file_atomically(target.string(), "new\n");
  CHECK(slurp(target) == "new\n");
  CHECK(entries(dir) == 1);

  CHECK_THROWS_AS(write_file_atomically((dir / "missing" / "x").string(), "x"), Error);
  try {
    write_file_atomically("/dev/full", "x");
    FAIL("writing /dev/full succeeded");
  } catch (const Error& e) {
    CHECK(e.code() == ExitCode::io_error);
  }
  fs::remove_all(dir);
}
