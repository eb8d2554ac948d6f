// writeFileAtomically and the image formats: what is at the output path is never lost or
// exposed — symlinks written through, FIFOs and character devices written into, other special
// files refused, a replaced file's mode and group kept, stale temporaries cleaned up.
#include "lightlab/image/output_file.h"

#include <fcntl.h>
#include <grp.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <stb_image.h>

#include "lightlab/image/image_file.h"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string error(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

class OutputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           fmt::format("lightlab-output-test-{}-{}", ::getpid(), info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputFile, WritesThroughASymlinkChainToItsTarget) {
  writeText(dir_ / "real.txt", "old");
  fs::create_directory(dir_ / "sub");
  fs::create_symlink("../real.txt", dir_ / "sub" / "hop");  // relative to the link's directory
  fs::create_symlink("sub/hop", dir_ / "link.txt");
  writeFileAtomically(dir_ / "link.txt", std::string_view("new"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.txt"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "sub" / "hop"));
  EXPECT_EQ(readAll(dir_ / "real.txt"), "new");
  EXPECT_EQ(filesIn(dir_), (std::vector<std::string>{"link.txt", "real.txt", "sub"}));
}

TEST_F(OutputFile, ADanglingSymlinkGetsItsTargetCreated) {
  fs::create_symlink("made.txt", dir_ / "link.txt");
  writeFileAtomically(dir_ / "link.txt", std::string_view("made"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.txt"));
  EXPECT_EQ(readAll(dir_ / "made.txt"), "made");
}

TEST_F(OutputFile, ASymlinkLoopIsRefused) {
  fs::create_symlink("b", dir_ / "a");
  fs::create_symlink("a", dir_ / "b");
  EXPECT_NE(error([&] {
              writeFileAtomically(dir_ / "a", std::string_view("x"));
            }).find("levels of symbolic links"),
            std::string::npos);
}

TEST_F(OutputFile, WritesIntoAFifoAsItIs) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = readAll(fifo); });  // opening blocks until the writer opens
  writeFileAtomically(fifo, std::string_view("through the pipe"));
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO is still a FIFO";
  EXPECT_EQ(filesIn(dir_), std::vector<std::string>{"fifo"});
}

TEST_F(OutputFile, WritesIntoACharacterDevice) {
  // A node of its own with /dev/null's numbers, so that /dev/null itself is never at risk.
  const fs::path null = dir_ / "null";
  if (::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
    GTEST_SKIP() << "mknod: " << std::strerror(errno);
  }
  writeFileAtomically(null, std::string_view("discarded"));
  struct stat st {};
  ASSERT_EQ(::lstat(null.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "still a character device";
  EXPECT_EQ(filesIn(dir_), std::vector<std::string>{"null"});
}

TEST_F(OutputFile, RefusesDirectoriesAndSocketsAndLeavesThem) {
  fs::create_directory(dir_ / "d");
  writeText(dir_ / "d" / "keep", "kept");
  EXPECT_NE(
      error([&] { writeFileAtomically(dir_ / "d", std::string_view("x")); }).find("is a directory"),
      std::string::npos);
  EXPECT_EQ(filesIn(dir_ / "d"), std::vector<std::string>{"keep"});

  const fs::path sock = dir_ / "s";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, sock.c_str(), sizeof addr.sun_path - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_NE(error([&] { writeFileAtomically(sock, std::string_view("x")); }).find("is a socket"),
            std::string::npos);
  ::close(fd);
  EXPECT_TRUE(fs::is_socket(sock));
  EXPECT_EQ(filesIn(dir_), (std::vector<std::string>{"d", "s"}));
}

TEST_F(OutputFile, AReplacedFileKeepsItsModeAndGroup) {
  const fs::path path = dir_ / "kept.txt";
  writeText(path, std::string(1 << 16, 'x'));
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  // Another group: any as root; else a supplementary group of ours, if we have one.
  gid_t group = ::getegid();
  if (::geteuid() == 0) {
    group = 4242;
  } else {
    std::vector<gid_t> groups(std::size_t(::getgroups(0, nullptr)));
    ::getgroups(int(groups.size()), groups.data());
    for (const gid_t g : groups) group = g != ::getegid() ? g : group;
  }
  ASSERT_EQ(::chown(path.c_str(), uid_t(-1), group), 0);
  writeFileAtomically(path, std::string_view("short"));
  EXPECT_EQ(readAll(path), "short");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(st.st_gid, group);
  EXPECT_EQ(filesIn(dir_), std::vector<std::string>{"kept.txt"});
}

TEST_F(OutputFile, ANewFileGetsTheUmasksMode) {
  const mode_t old = ::umask(027);
  writeFileAtomically(dir_ / "new.txt", std::string_view("n"));
  ::umask(old);
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "new.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST_F(OutputFile, StaleTemporariesOfDeadProcessesAreRemovedOnTheNextWrite) {
  // A pid that has exited (a child of ours, reaped), and one that runs (our parent).
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const std::string stale = fmt::format(".out.png.tmp-{}-0", child);
  const std::string live = fmt::format(".out.png.tmp-{}-3", ::getppid());
  const std::string other = fmt::format(".other.png.tmp-{}-0", child);
  for (const std::string& name : {stale, live, other}) writeText(dir_ / name, "half a file");
  writeFileAtomically(dir_ / "out.png", std::string_view("whole"));
  std::vector<std::string> expected{live, other, "out.png"};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(filesIn(dir_), expected);
  EXPECT_EQ(readAll(dir_ / "out.png"), "whole");
}

TEST_F(OutputFile, InspectSaysWhatIsThere) {
  EXPECT_EQ(inspectOutput("").kind, OutputTarget::Kind::Refused);
  EXPECT_EQ(inspectOutput(dir_ / "none").kind, OutputTarget::Kind::Absent);
  const OutputTarget missingDir = inspectOutput(dir_ / "no" / "x.png");
  EXPECT_EQ(missingDir.kind, OutputTarget::Kind::Refused);
  EXPECT_NE(missingDir.problem.find("No such file or directory"), std::string::npos)
      << missingDir.problem;
  writeText(dir_ / "f", "");
  fs::create_symlink("f", dir_ / "l");
  const OutputTarget link = inspectOutput(dir_ / "l");
  EXPECT_EQ(link.kind, OutputTarget::Kind::Regular);
  EXPECT_EQ(link.target, dir_ / "f");
}

// The formats by extension, each decoded again by stb_image.
TEST(ImageFile, EachExtensionWritesItsFormatOpaqueUnlessAlphaIsKept) {
  Image image(5, 3, {200, 100, 50, 140});
  image.at(0, 0) = {0, 0, 0, 0};
  const std::pair<const char*, ImageFormat> formats[] = {
      {"a.png", ImageFormat::Png}, {"a.JPG", ImageFormat::Jpeg}, {"a.jpeg", ImageFormat::Jpeg},
      {"a.bmp", ImageFormat::Bmp}, {"a.tga", ImageFormat::Tga},  {"fifo", ImageFormat::Png}};
  for (const auto& [name, format] : formats) EXPECT_EQ(imageFormatFor(name), format) << name;
  EXPECT_FALSE(imageFormatFor("a.gif"));
  for (const ImageFormat f :
       {ImageFormat::Png, ImageFormat::Jpeg, ImageFormat::Bmp, ImageFormat::Tga}) {
    for (const bool keepAlpha : {false, true}) {
      if (keepAlpha && !hasAlpha(f)) {
        EXPECT_THROW(encodeImage(image, f, true), std::invalid_argument);
        continue;
      }
      const std::vector<unsigned char> bytes = encodeImage(image, f, keepAlpha);
      int w = 0, h = 0, channels = 0;
      stbi_uc* px = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 4);
      ASSERT_NE(px, nullptr) << int(f);
      EXPECT_EQ(w, 5);
      EXPECT_EQ(h, 3);
      const int tolerance = f == ImageFormat::Jpeg ? 12 : 0;  // JPEG is lossy
      const stbi_uc* p = px + 4 * 7;                          // (2, 1)
      EXPECT_NEAR(p[0], 200, tolerance) << int(f);
      EXPECT_NEAR(p[1], 100, tolerance) << int(f);
      EXPECT_NEAR(p[2], 50, tolerance) << int(f);
      EXPECT_EQ(p[3], keepAlpha ? 140 : 255) << int(f) << " keepAlpha " << keepAlpha;
      stbi_image_free(px);
    }
  }
}

}  // namespace
}  // namespace lightlab
