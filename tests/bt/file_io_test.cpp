// bt::writeFileAtomic / bt::readTextFile: exact contents, overwrite, errors, and no temporary
// file left behind.
#include "bt/file_io.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace swarmbt {
namespace {

namespace fs = std::filesystem;

class FileIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "swarmbt_file_io_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// The names of the entries of the test directory.
  std::set<std::string> entries() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.insert(e.path().filename().string());
    return names;
  }
  fs::path dir_;
};

TEST_F(FileIoTest, WritesAndReadsBackExactly) {
  const std::string content = "<root>\n  <BehaviorTree/>\n</root>\n";
  std::string error;
  ASSERT_TRUE(bt::writeFileAtomic(path("tree.xml"), content, &error)) << error;
  EXPECT_EQ(bt::readTextFile(path("tree.xml")), content);
  EXPECT_EQ(entries(), (std::set<std::string>{"tree.xml"}));  // no temporary file left
}

TEST_F(FileIoTest, AWriteThroughASymlinkReplacesItsTargetAndKeepsTheLink) {
  // Once `fmt -i` on a link replaced the link by a file and left the target as it was.
  ASSERT_TRUE(bt::writeFileAtomic(path("target.xml"), "old"));
  fs::create_directory(dir_ / "sub");
  fs::create_symlink("../target.xml", dir_ / "sub" / "link.xml");  // relative, from another folder
  fs::create_symlink(dir_ / "sub" / "link.xml", dir_ / "link2.xml");  // a chain of two
  ASSERT_TRUE(bt::writeFileAtomic(path("link2.xml"), "new"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link2.xml"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "sub" / "link.xml"));
  EXPECT_EQ(bt::readTextFile(path("target.xml")), "new");
  EXPECT_EQ(entries(), (std::set<std::string>{"target.xml", "sub", "link2.xml"}));
}

TEST_F(FileIoTest, AReplacedFileKeepsItsMode) {
  ASSERT_TRUE(bt::writeFileAtomic(path("script"), "old"));
  ASSERT_EQ(::chmod(path("script").c_str(), 0750), 0);
  ASSERT_TRUE(bt::writeFileAtomic(path("script"), "new"));
  struct stat st;
  ASSERT_EQ(::stat(path("script").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0750u);
  ASSERT_TRUE(bt::writeFileAtomic(path("fresh"), "x"));  // a new file: 0644 less the umask
  ASSERT_EQ(::stat(path("fresh").c_str(), &st), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 07777, 0644u & ~mask);
}

TEST_F(FileIoTest, KeepsBinaryContentAndEmptyFiles) {
  const std::string content("a\0b\r\n\xff", 6);
  ASSERT_TRUE(bt::writeFileAtomic(path("bin"), content));
  EXPECT_EQ(bt::readTextFile(path("bin")), content);
  ASSERT_TRUE(bt::writeFileAtomic(path("empty"), ""));
  EXPECT_EQ(bt::readTextFile(path("empty")), std::string());
  EXPECT_EQ(fs::file_size(path("empty")), 0u);
}

TEST_F(FileIoTest, OverwritesWithShorterContent) {
  ASSERT_TRUE(bt::writeFileAtomic(path("f.txt"), "a long first version\n"));
  ASSERT_TRUE(bt::writeFileAtomic(path("f.txt"), "short\n"));
  EXPECT_EQ(bt::readTextFile(path("f.txt")), "short\n");
  EXPECT_EQ(entries(), (std::set<std::string>{"f.txt"}));
}

TEST_F(FileIoTest, AStaleTemporaryFileFromAnInterruptedWriteDoesNotLeakIntoTheResult) {
  // writeFileAtomic writes to PATH.tmp.PID.N; an interrupted earlier write may have left some
  // (here: one for each of the next values of N).
  for (int n = 0; n < 64; ++n) {
    std::ofstream out(path("f.txt") + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(n));
    out << "a much longer stale temporary content\n";
  }
  ASSERT_TRUE(bt::writeFileAtomic(path("f.txt"), "new\n"));
  EXPECT_EQ(bt::readTextFile(path("f.txt")), "new\n");
  for (const std::string& e : entries())  // nothing but the target and the stale files
    EXPECT_TRUE(e == "f.txt" || e.rfind("f.txt.tmp.", 0) == 0) << e;
}

TEST_F(FileIoTest, ThreadsWritingTheSamePathDoNotShareATemporaryFile) {
  std::vector<std::thread> threads;
  std::atomic<int> failures{0};
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      const std::string text(1000, static_cast<char>('a' + t));
      for (int i = 0; i < 50; ++i)
        if (!bt::writeFileAtomic(path("f.txt"), text)) ++failures;
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  const auto text = bt::readTextFile(path("f.txt"));
  ASSERT_TRUE(text);
  ASSERT_EQ(text->size(), 1000u);
  EXPECT_EQ(text->find_first_not_of(text->front()), std::string::npos);  // one writer's text, whole
  EXPECT_EQ(entries(), (std::set<std::string>{"f.txt"}));
}

TEST_F(FileIoTest, AMissingDirectoryIsAnErrorAndCreatesNothing) {
  std::string error;
  EXPECT_FALSE(bt::writeFileAtomic(path("no/such/dir/f.txt"), "x", &error));
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
  EXPECT_TRUE(entries().empty());
  EXPECT_FALSE(bt::writeFileAtomic(path("no/f.txt"), "x"));  // no error string asked for
}

TEST_F(FileIoTest, AFailedRenameLeavesNoTemporaryFileAndTheTargetAlone) {
  // The target is a non-empty directory: the temporary file can be written, the rename fails.
  fs::create_directory(path("target"));
  ASSERT_TRUE(bt::writeFileAtomic(path("target/inside"), "keep"));
  std::string error;
  EXPECT_FALSE(bt::writeFileAtomic(path("target"), "new", &error));
  EXPECT_NE(error.find("rename"), std::string::npos) << error;
  EXPECT_EQ(entries(), (std::set<std::string>{"target"}));
  EXPECT_EQ(bt::readTextFile(path("target/inside")), "keep");
}

TEST_F(FileIoTest, ReadingAMissingFileIsAnError) {
  std::string error;
  EXPECT_EQ(bt::readTextFile(path("missing.xml"), &error), std::nullopt);
  EXPECT_EQ(error, "No such file or directory");
  EXPECT_EQ(bt::readTextFile(path("missing.xml")), std::nullopt);
}

TEST_F(FileIoTest, ReadingADirectoryIsAnError) {
  std::string error;
  EXPECT_EQ(bt::readTextFile(dir_.string(), &error), std::nullopt);
  EXPECT_EQ(error, "Is a directory");
}

// Issue 29, item 3: an output path that is a device or a FIFO is written into, never replaced
// by a regular file (as root a rename would have replaced the system's /dev/null).
TEST_F(FileIoTest, ADeviceIsWrittenIntoNotReplaced) {
  struct stat before {};
  ASSERT_EQ(::stat("/dev/null", &before), 0);
  ASSERT_TRUE(S_ISCHR(before.st_mode));
  std::string error;
  EXPECT_TRUE(bt::writeFileAtomic("/dev/null", "text", &error)) << error;
  struct stat after {};
  ASSERT_EQ(::stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(after.st_rdev, before.st_rdev);
  if (::access("/dev/full", W_OK) == 0) {
    EXPECT_FALSE(bt::writeFileAtomic("/dev/full", "text", &error));
    EXPECT_EQ(error, "write: No space left on device");
    struct stat full {};
    ASSERT_EQ(::stat("/dev/full", &full), 0);
    EXPECT_TRUE(S_ISCHR(full.st_mode));
  }
}

TEST_F(FileIoTest, AFifoIsWrittenIntoNotReplaced) {
  const std::string fifo = path("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo, std::ios::binary);
    received.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  });
  std::string error;
  EXPECT_TRUE(bt::writeFileAtomic(fifo, "through the pipe", &error)) << error;
  reader.join();
  EXPECT_EQ(received, "through the pipe");
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(entries(), std::set<std::string>{"pipe"});
}

// Issue 29, item 11: an endless stream is refused at the input limit, not read until memory runs out.
TEST_F(FileIoTest, AnEndlessStreamIsRefusedAtTheInputLimit) {
  std::string error;
  EXPECT_FALSE(bt::readTextFile("/dev/zero", &error));
  EXPECT_EQ(error, "larger than the 512 MiB an input may have");
}

}  // namespace
}  // namespace swarmbt
