// SHA-256 against the FIPS 180-4 / NIST example vectors, a file hashed in blocks against its
// bytes hashed at once, and the input log the readers fill.
#include "tabletop/core/inputs.hpp"

#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tabletop/core/error.hpp"

namespace tabletop {
namespace {

namespace fs = std::filesystem;

TEST(Sha256, MatchesTheStandardsExamples) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // Two blocks: the 448-bit message leaves no room for the length in the first.
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, AFileHashesAsItsBytes) {
  const fs::path file = fs::temp_directory_path() / "tabletop_sha256_test.bin";
  std::string bytes;
  for (int i = 0; i < 200003; ++i) bytes += static_cast<char>((i * 7919) % 251);  // > 3 blocks
  std::ofstream(file, std::ios::binary) << bytes;
  EXPECT_EQ(sha256_file(file), sha256_hex(bytes));
  fs::remove(file);
  EXPECT_THROW(sha256_file(file), IoError);
}

TEST(NotedInputs, AreSortedUniqueAbsoluteAndDescribed) {
  clear_noted_inputs();
  const fs::path dir = fs::temp_directory_path() / "tabletop_inputs_test";
  fs::create_directories(dir);
  std::ofstream(dir / "b.txt") << "bee";
  std::ofstream(dir / "a.txt") << "ay";
  std::vector<std::thread> readers;
  for (int t = 0; t < 4; ++t) {
    readers.emplace_back([&] {
      note_input(dir / "b.txt");
      note_input(dir / "." / "a.txt");
    });
  }
  for (std::thread& r : readers) r.join();
  note_input(dir / "gone.txt");  // noted, then missing: left out of the description
  const std::vector<fs::path> noted = noted_inputs();
  ASSERT_EQ(noted.size(), 3u);
  EXPECT_EQ(noted[0], (fs::absolute(dir) / "a.txt").lexically_normal());
  const std::vector<InputFile> d = describe_noted_inputs();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[1].bytes, 3u);
  EXPECT_EQ(d[1].sha256, sha256_hex("bee"));
  clear_noted_inputs();
  EXPECT_TRUE(noted_inputs().empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tabletop
