// The one path-collision check of the CLI: before any work, every command hands it the files
// it will write, and it refuses (core::InputError, exit 2) any output that is the same file as
// one of the command's inputs or as another of its outputs. Without it, `export --gains G
// --out G`, `tune --history H --out H` or `verify --gains G --json G` overwrote the input.
//
// "The same file" is decided by the file system, not by the strings: two existing paths are
// the same file when they have the same device and inode (hard links, symbolic links,
// `./a/../g.yaml`); an output that does not exist yet is compared by its resolved parent
// directory plus its name. The inputs are the ones named (options, files a config names) plus
// every file the command has read so far (io::FilesRead), so a plant named inside a tuning
// problem is protected as well as one given on the command line.
//
// No output may lie inside another output file (`--out a/c.yaml --report a/c.yaml`: the traces
// a/c.yaml/<log>_validation.csv would need the plant file to be a directory), and no output
// file may be, or contain, an output directory.
//
// A directory output (`run --out D`) protects its whole tree: no input may lie under it.
#pragma once

#include <string>
#include <vector>

namespace ninatune::app {

struct NamedPath {
  std::string option;  // "--out", "--history", "tuning.plant", ...
  std::string path;
};

// Throws core::InputError naming both options and paths at the first collision.
void CheckNoPathCollisions(const std::vector<NamedPath>& inputs,
                           const std::vector<NamedPath>& outputs,
                           const std::vector<NamedPath>& output_trees = {});

// Throws core::InputError naming both when a file of `first` is the same file (as above) as
// one of `second`: two roles that must not share a file, e.g. `identify --log L --validate L`,
// a "validation" on the data the fit was made on. `why` ends the message.
void CheckDistinctInputs(const std::vector<NamedPath>& first, const std::vector<NamedPath>& second,
                         const std::string& why);

// The logs of an identification (`identify --log/--validate`, `run`'s
// pipeline.identify.logs/validate): no validation log may be one of the estimation logs, and no
// estimation log may be given twice, either as the same file (CheckDistinctInputs) or as a
// copy with the same bytes (two non-empty regular files of one size and content; a pipe is
// not read here). A recording given twice counted twice: its information doubled, and its
// intervals narrowed (by sqrt(2) where no prior acts), exit 0. core::InputError naming the
// second of the two. Validation logs are not checked against each other.
void CheckIdentificationLogs(const std::vector<NamedPath>& validation,
                             const std::vector<NamedPath>& estimation);

}  // namespace ninatune::app
