#include "lightlab/image/output_file.h"

#include "posix_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <climits>
#include <optional>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

using detail::errnoText;
using detail::fail;
using detail::Fd;

// Writes all of bytes to fd, resuming after short writes and EINTR; returns 0 or the errno.
int writeAll(int fd, std::span<const unsigned char> bytes) {
  const unsigned char* p = bytes.data();
  std::size_t size = bytes.size();
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

// Makes a rename or link in dir durable. Best effort: it has already succeeded, and some file
// systems refuse fsync on directories.
void syncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

fs::path directoryOf(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

// The prefix of the temporary names of target `name`: `.<name>.tmp-`, then `<pid>-<n>`.
std::string temporaryPrefix(const fs::path& name) {
  return fmt::format(".{}.tmp-", name.string());
}

// The pid in a temporary's name `<prefix><pid>-<n>`, if the name has exactly that form.
std::optional<pid_t> temporaryPid(std::string_view entry, std::string_view prefix) {
  if (!entry.starts_with(prefix)) return std::nullopt;
  entry.remove_prefix(prefix.size());
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(entry.data(), entry.data() + entry.size(), pid);
  if (ec != std::errc() || pid <= 0 || end == entry.data() + entry.size() || *end != '-') {
    return std::nullopt;
  }
  const std::string_view counter(end + 1, entry.data() + entry.size() - (end + 1));
  if (counter.empty() || counter.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  return pid;
}

// Removes the temporaries of target `name` in dir whose process is gone (killed during an
// earlier write). Those of running processes, this one included, are theirs to finish.
void removeStaleTemporaries(const fs::path& dir, const fs::path& name) {
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return;
  const std::string prefix = temporaryPrefix(name);
  while (const dirent* e = ::readdir(d)) {
    const std::optional<pid_t> pid = temporaryPid(e->d_name, prefix);
    if (!pid || *pid == ::getpid()) continue;
    if (::kill(*pid, 0) == 0 || errno != ESRCH) continue;  // running (EPERM: someone else's)
    struct stat st {};
    const fs::path stale = dir / e->d_name;
    if (::lstat(stale.c_str(), &st) == 0 && S_ISREG(st.st_mode)) ::unlink(stale.c_str());
  }
  ::closedir(d);
}

// Gives the new file what the one it replaces had: owner and group where allowed (root may set
// both, a user a group of theirs; otherwise the new file is the writer's, as with cp), then the
// permission bits (after chown, which may clear set-user-ID and set-group-ID). Returns 0 or the
// errno of fchmod.
int keepAttributes(int fd, const struct stat& old) {
  if (::fchown(fd, old.st_uid, old.st_gid) != 0) (void)::fchown(fd, uid_t(-1), old.st_gid);
  return ::fchmod(fd, old.st_mode & 07777) == 0 ? 0 : errno;
}

// A name for a temporary of target in its directory, not yet used: pid keeps processes apart, the
// counter keeps threads of one process apart.
fs::path temporaryName(const fs::path& dir, const fs::path& name) {
  static std::atomic<unsigned> counter{0};
  return dir / fmt::format("{}{}-{}", temporaryPrefix(name), ::getpid(), counter++);
}

// Gives the unnamed O_TMPFILE file fd the name dest; returns 0 or the errno (EEXIST if dest
// exists). Through /proc/self/fd (any user), else AT_EMPTY_PATH (needs CAP_DAC_READ_SEARCH).
int linkTmpfile(int fd, const fs::path& dest) {
  const std::string proc = fmt::format("/proc/self/fd/{}", fd);
  if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, dest.c_str(), AT_SYMLINK_FOLLOW) == 0) return 0;
  const int viaProc = errno;
  if (viaProc == EEXIST) return EEXIST;
  if (::linkat(fd, "", AT_FDCWD, dest.c_str(), AT_EMPTY_PATH) == 0) return 0;
  return viaProc;
}

// The atomic replacement of target (a regular file, or nothing). Returns false when the file
// system offers no O_TMPFILE or its file cannot be linked, so that the caller falls back to a
// named temporary; throws on any other failure.
bool replaceViaTmpfile(const char* function, const fs::path& path, const fs::path& target,
                       std::span<const unsigned char> bytes, const struct stat* old) {
  const fs::path dir = directoryOf(target);
  Fd file(::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666));
  if (file.get() < 0) return false;  // EOPNOTSUPP, EISDIR (old kernels), ...: no O_TMPFILE here
  if (const int e = writeAll(file.get(), bytes))
    fail(function, path, "write failed: " + errnoText(e));
  if (old != nullptr) {
    if (const int e = keepAttributes(file.get(), *old)) {
      fail(function, path, "cannot keep the file's mode: " + errnoText(e));
    }
  }
  if (::fsync(file.get()) != 0) fail(function, path, "fsync failed: " + errnoText(errno));

  // A new file gets its name at once; an existing one is replaced by rename(2) from a temporary
  // name, which is the only moment a temporary is visible.
  if (old == nullptr) {
    const int e = linkTmpfile(file.get(), target);
    if (e == 0) {
      syncDirectory(dir);
      return true;
    }
    if (e != EEXIST) return false;
  }
  fs::path tmp;
  int e = EEXIST;
  for (int attempt = 0; attempt < 100 && e == EEXIST; ++attempt) {
    tmp = temporaryName(dir, target.filename());
    e = linkTmpfile(file.get(), tmp);
  }
  if (e != 0) return false;
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int renameError = errno;
    ::unlink(tmp.c_str());
    fail(function, path, "rename failed: " + errnoText(renameError));
  }
  syncDirectory(dir);
  return true;
}

// The same through a named temporary file beside the target, for file systems without
// O_TMPFILE.
void replaceViaNamedTemporary(const char* function, const fs::path& path, const fs::path& target,
                              std::span<const unsigned char> bytes, const struct stat* old) {
  const fs::path dir = directoryOf(target);
  fs::path tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = temporaryName(dir, target.filename());
    // O_EXCL: never write into someone else's temporary file.
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    fail(function, path, fmt::format("cannot create '{}': {}", tmp.string(), errnoText(errno)));
  }
  Fd file(fd);
  auto failRemoving = [&](const char* step, int error) {
    if (file.get() >= 0) file.closeChecked();
    ::unlink(tmp.c_str());
    fail(function, path, fmt::format("{} failed: {}", step, errnoText(error)));
  };
  if (const int e = writeAll(file.get(), bytes)) failRemoving("write", e);
  if (old != nullptr) {
    if (const int e = keepAttributes(file.get(), *old)) failRemoving("fchmod", e);
  }
  if (::fsync(file.get()) != 0) failRemoving("fsync", errno);
  if (const int e = file.closeChecked()) failRemoving("close", e);
  if (::rename(tmp.c_str(), target.c_str()) != 0) failRemoving("rename", errno);
  syncDirectory(dir);
}

// Writes into a character device or FIFO, as cp does: no temporary, no truncation.
void writeIntoStream(const char* function, const fs::path& path, const fs::path& target,
                     std::span<const unsigned char> bytes) {
  Fd file(::open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC));
  if (file.get() < 0) fail(function, path, "cannot open: " + errnoText(errno));
  struct stat st {};
  if (::fstat(file.get(), &st) != 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
    fail(function, path, "was replaced while being opened");  // never write into a file in place
  }
  if (const int e = writeAll(file.get(), bytes))
    fail(function, path, "write failed: " + errnoText(e));
  if (const int e = file.closeChecked()) fail(function, path, "close failed: " + errnoText(e));
}

}  // namespace

OutputTarget inspectOutput(const fs::path& path) {
  OutputTarget t;
  t.target = path;
  if (path.empty()) {
    t.problem = "the path is empty";
    return t;
  }
  // What the kernel finds at the end of every link, /proc's (/dev/stdout, /dev/fd/N) included.
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (!exists && errno != ENOENT) {
    t.problem = errnoText(errno);  // ELOOP, ENOTDIR, EACCES, ...
    return t;
  }
  if (exists) {
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      t.kind = OutputTarget::Kind::Stream;  // opened by the path given: the kernel follows it
      return t;
    }
    if (S_ISDIR(st.st_mode)) {
      t.problem = "is a directory";
    } else if (S_ISSOCK(st.st_mode)) {
      t.problem = "is a socket";
    } else if (S_ISBLK(st.st_mode)) {
      t.problem = "is a block device";
    } else if (!S_ISREG(st.st_mode)) {
      t.problem = "is not a regular file";
    }
    if (!t.problem.empty()) return t;
  }
  // A file to create or replace: its name, with every symlink at the end of the path followed
  // (those inside it the kernel follows itself), is where the new file is linked in.
  fs::path p = path;
  struct stat ls {};
  for (int hops = 0; ::lstat(p.c_str(), &ls) == 0 && S_ISLNK(ls.st_mode); ++hops) {
    char buffer[PATH_MAX];
    const ssize_t n = ::readlink(p.c_str(), buffer, sizeof buffer);
    if (hops >= 40 || n < 0 || std::size_t(n) >= sizeof buffer) {
      t.problem =
          hops >= 40 ? errnoText(ELOOP) : "cannot read the symbolic link '" + p.string() + "'";
      return t;
    }
    const fs::path link(std::string(buffer, std::size_t(n)));
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  t.target = p;
  if (exists) {
    // The name found must be the file the kernel found (not so behind /proc's links to a
    // deleted file or a pipe, or when the links change meanwhile).
    if (::lstat(p.c_str(), &ls) != 0 || ls.st_dev != st.st_dev || ls.st_ino != st.st_ino) {
      t.problem = "is a link to a file that has no name to replace";
      return t;
    }
    t.kind = OutputTarget::Kind::Regular;
    return t;
  }
  const fs::path dir = directoryOf(p);
  struct stat ds {};
  const bool found = ::stat(dir.c_str(), &ds) == 0;
  if (!found || !S_ISDIR(ds.st_mode)) {
    const int e = found ? ENOTDIR : errno;
    t.problem = fmt::format("cannot be created: directory '{}': {}", dir.string(), errnoText(e));
    return t;
  }
  t.kind = OutputTarget::Kind::Absent;
  return t;
}

void writeFileAtomically(const fs::path& path, std::span<const unsigned char> bytes,
                         const char* function) {
  const OutputTarget t = inspectOutput(path);
  switch (t.kind) {
    case OutputTarget::Kind::Refused:
      fail(function, path, t.problem);
    case OutputTarget::Kind::Stream:
      writeIntoStream(function, path, t.target, bytes);
      return;
    case OutputTarget::Kind::Absent:
    case OutputTarget::Kind::Regular:
      break;
  }
  struct stat old {};
  const bool replacing =
      t.kind == OutputTarget::Kind::Regular && ::stat(t.target.c_str(), &old) == 0;
  removeStaleTemporaries(directoryOf(t.target), t.target.filename());
  if (!replaceViaTmpfile(function, path, t.target, bytes, replacing ? &old : nullptr)) {
    replaceViaNamedTemporary(function, path, t.target, bytes, replacing ? &old : nullptr);
  }
}

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
  writeFileAtomically(
      path, std::span<const unsigned char>(reinterpret_cast<const unsigned char*>(bytes.data()),
                                           bytes.size()));
}

}  // namespace lightlab
