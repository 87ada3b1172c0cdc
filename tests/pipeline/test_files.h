// Temporary folders and small files for the pipeline tests.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace surfcap::test {

/// A fresh folder under /tmp, removed with its contents when the object goes.
class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/surfcap-test-XXXXXX";
    path_ = ::mkdtemp(pattern);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline void WriteFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline bool Exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

/// The integer a shell command prints (0 if it prints none).
inline int CommandInteger(const std::string& cmd) {
  FILE* p = ::popen(cmd.c_str(), "r");
  int n = 0;
  if (p) {
    if (std::fscanf(p, "%d", &n) != 1) n = 0;
    ::pclose(p);
  }
  return n;
}

/// Number of entries in a folder (0 if it does not exist).
inline int CountEntries(const std::string& dir) {
  return CommandInteger("ls -A '" + dir + "' 2>/dev/null | wc -l");
}

/// The temporaries process `pid` (-1: this one) holds in `dir` (an absolute path): its named ones
/// (NAME.tmp-PID-N) and the unnamed ones it has open (O_TMPFILE: /proc/PID/fd links to "DIR/#INODE
/// (deleted)").
inline int CountTemporaries(const std::string& dir, int pid = -1) {
  return CommandInteger("(ls -A '" + dir + "' 2>/dev/null | grep '\\.tmp-'; ls -l /proc/" +
                        std::to_string(pid < 0 ? ::getpid() : pid) + "/fd 2>/dev/null | grep -F -- '" + dir +
                        "/#') | wc -l");
}

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `command` through the shell, capturing stdout and stderr.
inline CommandResult Run(const std::string& command) {
  char pattern[] = "/tmp/surfcap-cmd-XXXXXX";
  const std::string dir = ::mkdtemp(pattern);
  const int status = std::system((command + " > '" + dir + "/out' 2> '" + dir + "/err'").c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(dir + "/out");
  r.err = ReadFile(dir + "/err");
  std::system(("rm -rf '" + dir + "'").c_str());
  return r;
}

/// The names in a folder, sorted as `ls` sorts them (empty if it does not exist).
inline std::vector<std::string> FilesIn(const std::string& dir) {
  const CommandResult ls = Run("ls -A '" + dir + "'");
  std::vector<std::string> names;
  std::istringstream in(ls.out);
  for (std::string name; std::getline(in, name);) names.push_back(name);
  return names;
}

}  // namespace surfcap::test
