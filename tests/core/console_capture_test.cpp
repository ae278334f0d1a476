// ConsoleCapture: what C stdio, C++ streams and raw writes send to fds 1 and 2 inside the scope
// is kept, not shown, and the console works again after it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "tabletop/core/console_capture.hpp"

namespace tabletop {
namespace {

TEST(ConsoleCapture, KeepsWhatThirdPartyCodePrintsAndRestoresTheConsole) {
  testing::internal::CaptureStderr();  // gtest's own capture sees only what escapes ours
  std::string kept;
  {
    ConsoleCapture c;
    std::fprintf(stderr, "Vertex pair not in list 2\n");
    std::cerr << "from cerr\n";
    std::printf("from printf\n");
    const char raw[] = "raw\n";
    ASSERT_EQ(::write(STDERR_FILENO, raw, 4), 4);
    kept = c.finish();
    EXPECT_EQ(c.finish(), kept);  // a second finish is harmless
  }
  std::fprintf(stderr, "after\n");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "after\n");
  EXPECT_NE(kept.find("Vertex pair not in list 2\n"), std::string::npos);
  EXPECT_NE(kept.find("from cerr\n"), std::string::npos);
  EXPECT_NE(kept.find("from printf\n"), std::string::npos);
  EXPECT_NE(kept.find("raw\n"), std::string::npos);
}

}  // namespace
}  // namespace tabletop
