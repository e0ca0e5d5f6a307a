// A fresh directory under /tmp for the files of one test (/tmp/skid_<tag>_XXXXXX), removed with everything in it
// when the object goes out of scope, so that a test run leaves nothing behind.
#pragma once

#include <stdlib.h>  // mkdtemp (POSIX)

#include <filesystem>
#include <string>
#include <system_error>

namespace skid::test {

class TempDir {
 public:
  explicit TempDir(const char* tag) {
    std::string tmpl = "/tmp/skid_" + std::string(tag) + "_XXXXXX";
    if (const char* d = ::mkdtemp(tmpl.data()); d != nullptr) path_ = d;
  }
  ~TempDir() {
    std::error_code ec;  // a file still open elsewhere is not the test's failure
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// The directory's path; empty if it could not be made.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace skid::test
