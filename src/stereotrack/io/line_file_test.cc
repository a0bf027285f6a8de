// A line file the system stops taking part-way through a line (a file-size limit, as a full
// disk does) keeps its whole lines only, and says so naming the file.

#include "stereotrack/io/line_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

TEST(LineFile, AFullDiskLeavesWholeLinesAndAnErrorNamingTheFile) {
  TestFolder folder;
  const std::string path = folder / "rows.jsonl";
  // A limit of 1000 bytes on every file this process writes (each test runs in a process of its
  // own); ignored, SIGXFSZ turns a write past it into EFBIG, as the program's main does.
  signal(SIGXFSZ, SIG_IGN);
  rlimit old_limit;
  getrlimit(RLIMIT_FSIZE, &old_limit);
  rlimit limit = old_limit;
  limit.rlim_cur = 1000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  std::string message;
  int written = 0;
  {
    LineFile file(path, "--jsonl " + path);
    const std::string line = R"({"frame": 123, "x": 0.12345678})";  // 31 bytes and '\n'
    try {
      for (; written < 100; ++written) file.Write(line);
    } catch (const Error& e) {
      message = e.what();
    }
    EXPECT_NO_THROW(file.Close());
  }
  setrlimit(RLIMIT_FSIZE, &old_limit);
  EXPECT_EQ(written, 31);  // 31 x 32 = 992 bytes; the 32nd line only in part
  EXPECT_NE(message.find("--jsonl " + path + ": writing failed"), std::string::npos) << message;
  EXPECT_NE(message.find("keeps its 31 whole lines"), std::string::npos) << message;
  EXPECT_EQ(std::filesystem::file_size(path), 31u * 32u);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().back(), '\n');
}

TEST(LineFile, AFileThatCannotBeCreatedIsNamed) {
  try {
    LineFile("/nonexistent/folder/rows.csv", "--out /nonexistent/folder/rows.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--out /nonexistent/folder/rows.csv: cannot be written"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace stereotrack
