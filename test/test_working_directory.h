// A private current directory for a test that runs CGAL 5.5's iterative authalic
// parameterizer: it writes its debug file last_solve.off into the current directory, so two
// such tests run side by side by ctest -j in one directory would meet each other's file (the
// library then refuses to overwrite it, and the test fails at random).
#ifndef DDT_TEST_WORKING_DIRECTORY_H
#define DDT_TEST_WORKING_DIRECTORY_H

#include <unistd.h>

#include <filesystem>
#include <string>

class Private_working_directory {
public:
  explicit Private_working_directory(const std::string& name)
      : previous_(std::filesystem::current_path()),
        path_(std::filesystem::temp_directory_path() /
              ("ddt_cwd_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
    std::filesystem::current_path(path_);
  }
  Private_working_directory(const Private_working_directory&) = delete;
  Private_working_directory& operator=(const Private_working_directory&) = delete;
  ~Private_working_directory() {
    std::error_code ignored;
    std::filesystem::current_path(previous_, ignored);
    std::filesystem::remove_all(path_, ignored);
  }

private:
  std::filesystem::path previous_, path_;
};

#endif // DDT_TEST_WORKING_DIRECTORY_H
