// Helpers shared by the io tests: a per-test scratch directory, the repository path, and an
// assertion that a call throws core::InputError naming a given file, line and key.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "src/core/input_error.h"

#ifndef NINATUNE_SOURCE_DIR
#error "NINATUNE_SOURCE_DIR (the repository root, a string literal) must be defined"
#endif

namespace ninatune::io::testing {

// Absolute path of a file in the repository, e.g. SourcePath("configs/plants/rig_2kg.yaml").
inline std::string SourcePath(const std::string& relative) {
  return (std::filesystem::path(NINATUNE_SOURCE_DIR) / relative).string();
}

// A fresh directory per test (suite, name and pid in its name), removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "ninatune_io_";
    name += info != nullptr ? std::string(info->test_suite_name()) + "_" + info->name() : "test";
    name += "_" + std::to_string(::getpid());
    path_ = std::filesystem::path(::testing::TempDir()) / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
  }

  const std::filesystem::path& path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  // Writes `text` to `name` (plain ofstream: the code under test is not used to set up tests).
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string file = File(name);
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  // Names of all entries in the directory, sorted.
  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

// Passes when `call` throws core::InputError with exactly this file, line and key and a
// message containing `fragment` (and what() naming all of them).
inline ::testing::AssertionResult ThrowsInputError(const std::function<void()>& call,
                                                   const std::string& file, int line,
                                                   const std::string& key,
                                                   const std::string& fragment) {
  try {
    call();
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    std::ostringstream problems;
    if (e.file() != file) problems << " file '" << e.file() << "' != '" << file << "';";
    if (e.line() != line) problems << " line " << e.line() << " != " << line << ";";
    if (e.key() != key) problems << " key '" << e.key() << "' != '" << key << "';";
    if (!Contains(what, fragment)) problems << " message lacks '" << fragment << "';";
    if (!Contains(what, file)) problems << " what() lacks the file;";
    if (line > 0 && !Contains(what, ":" + std::to_string(line) + ":")) {
      problems << " what() lacks the line;";
    }
    // A key that is its file (a flag: "--cutoff-hz") is named once, as the file.
    if (!key.empty() && key != file && !Contains(what, "'" + key + "'")) {
      problems << " what() lacks the key;";
    }
    if (!key.empty() && key == file && Contains(what, "'" + key + "'")) {
      problems << " what() names the flag twice;";
    }
    if (problems.str().empty()) return ::testing::AssertionSuccess() << what;
    return ::testing::AssertionFailure() << problems.str() << " in: " << what;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw another exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace ninatune::io::testing
