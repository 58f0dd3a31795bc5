// Reading a whole input file as text, with the errors every loader reports the same way:
// a missing file, a directory where a file should be and an unreadable file are
// core::InputError naming the path (exit code 2). An empty file is returned as "" so that
// the format's parser can say what it expected.
//
// Bounded: every loader (YAML, CSV, JSON) reads through ReadTextFile, which refuses a file
// larger than its limit before reading it (regular files: by their size) or as soon as the
// limit is passed (pipes, /dev/stdin, which are read to their end, never judged by a size of
// 0). The limits (input_limits below) name themselves and how to raise them in the message.
//
// Every file read is recorded (device, inode, resolved path): the CLI checks its outputs
// against them (app/path_collision.h), so no command overwrites one of its inputs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ninatune::io {

// A limit of the input readers: its value and the environment variable that raises it.
struct InputLimit {
  std::size_t value = 0;
  const char* variable = "";  // e.g. "NINATUNE_MAX_INPUT_MB"
  const char* unit = "";      // "MB" (value in bytes, variable in MiB) or "" (a count)
};

// Any input file (logs, traces): 256 MiB (parsed, ~1 GB at most); NINATUNE_MAX_INPUT_MB.
InputLimit MaxInputBytes();
// A YAML document: 4 MiB (yaml-cpp needs ~100 bytes of memory per byte); NINATUNE_MAX_YAML_MB.
InputLimit MaxYamlBytes();
// Nodes of a YAML document after alias expansion: 1,000,000; NINATUNE_MAX_YAML_NODES.
InputLimit MaxYamlNodes();
// "the limit is 4 MiB (set NINATUNE_MAX_YAML_MB=<MiB> to raise it)".
std::string DescribeLimit(const InputLimit& limit);

std::string ReadTextFile(const std::string& path);
std::string ReadTextFile(const std::string& path, const InputLimit& limit);

// What identifies a file: device and inode, and its absolute, normalised path.
struct FileIdentity {
  std::uint64_t device = 0;
  std::uint64_t inode = 0;
  std::string resolved;
};
// nullopt when `path` does not exist.
std::optional<FileIdentity> IdentifyFile(const std::string& path);
// Every file ReadTextFile has read in this process (each once), in the order first read.
std::vector<FileIdentity> FilesRead();

}  // namespace ninatune::io
