#include "src/app/path_collision.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "src/core/input_error.h"
#include "src/io/text_file.h"

namespace ninatune::app {
namespace {

namespace fs = std::filesystem;

// A path as the file system sees it: the inode when the file exists, else the resolved
// parent directory plus the name.
struct Resolved {
  NamedPath named;
  std::optional<io::FileIdentity> identity;
  std::string resolved;
};

std::string ResolveMissing(const std::string& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  const fs::path parent = fs::weakly_canonical(absolute.parent_path(), ec);
  return (ec ? absolute.lexically_normal() : parent / absolute.filename()).string();
}

Resolved Resolve(const NamedPath& named) {
  Resolved r{named, io::IdentifyFile(named.path), ""};
  r.resolved = r.identity ? r.identity->resolved : ResolveMissing(named.path);
  return r;
}

bool SameFile(const Resolved& a, const Resolved& b) {
  if (a.identity && b.identity) {
    return a.identity->device == b.identity->device && a.identity->inode == b.identity->inode;
  }
  return a.resolved == b.resolved;
}

bool Under(const std::string& path, const std::string& dir) {
  const fs::path p(path);
  const fs::path d(dir);
  auto pi = p.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return pi != p.end();
}

// Two non-empty regular files of one size with the same bytes: a copy. Anything else (a pipe,
// an empty, missing or unreadable file, which its loader reports) is not compared.
bool SameBytes(const NamedPath& a, const NamedPath& b) {
  std::error_code ec;
  if (a.path.empty() || b.path.empty() || !fs::is_regular_file(a.path, ec) ||
      !fs::is_regular_file(b.path, ec)) {
    return false;
  }
  const std::uintmax_t size = fs::file_size(a.path, ec);
  if (ec || size == 0 || fs::file_size(b.path, ec) != size || ec)
    return false;  // empty: the loader says so
  std::ifstream fa(a.path, std::ios::binary), fb(b.path, std::ios::binary);
  if (!fa || !fb) return false;
  return std::equal(std::istreambuf_iterator<char>(fa), std::istreambuf_iterator<char>(),
                    std::istreambuf_iterator<char>(fb), std::istreambuf_iterator<char>());
}

std::string Name(const NamedPath& p) {
  return p.option.empty() ? fmt::format("'{}'", p.path) : fmt::format("{} '{}'", p.option, p.path);
}

// Refuses the output `inner` when it lies inside the output file `outer`: `outer` would have
// to be a directory and a file at once (`identify --out a/c.yaml --report a/c.yaml`).
void CheckNotInsideFile(const Resolved& inner, const Resolved& outer) {
  if (!Under(inner.resolved, outer.resolved)) return;
  throw core::InputError(inner.named.path, 0, inner.named.option,
                         fmt::format("the output lies inside the output file {}, which would "
                                     "have to be a directory as well (choose paths apart)",
                                     Name(outer.named)));
}

}  // namespace

void CheckNoPathCollisions(const std::vector<NamedPath>& inputs,
                           const std::vector<NamedPath>& outputs,
                           const std::vector<NamedPath>& output_trees) {
  std::vector<Resolved> in;
  for (const NamedPath& p : inputs) {
    if (!p.path.empty()) in.push_back(Resolve(p));
  }
  for (const io::FileIdentity& f : io::FilesRead()) {
    in.push_back({{"an input file", f.resolved}, f, f.resolved});
  }
  std::vector<Resolved> out;
  for (const NamedPath& p : outputs) {
    if (p.path.empty()) continue;
    const Resolved o = Resolve(p);
    for (const Resolved& i : in) {
      if (SameFile(o, i)) {
        throw core::InputError(
            p.path, 0, p.option,
            fmt::format("the output is the same file as the input {}; writing it would destroy "
                        "the input (choose another output path)",
                        Name(i.named)));
      }
    }
    for (const Resolved& other : out) {
      if (SameFile(o, other)) {
        throw core::InputError(p.path, 0, p.option,
                               fmt::format("the output is the same file as the output {}; one "
                                           "would overwrite the other",
                                           Name(other.named)));
      }
      CheckNotInsideFile(o, other);
      CheckNotInsideFile(other, o);
    }
    out.push_back(o);
  }
  for (const NamedPath& tree : output_trees) {
    if (tree.path.empty()) continue;
    const Resolved resolved_tree = Resolve(tree);
    for (const Resolved& file : out) {
      if (resolved_tree.resolved == file.resolved) {
        throw core::InputError(tree.path, 0, tree.option,
                               fmt::format("the output directory is the output file {}; it "
                                           "cannot be both (choose another path)",
                                           Name(file.named)));
      }
      CheckNotInsideFile(resolved_tree, file);
    }
    const std::string dir = resolved_tree.resolved;
    for (const Resolved& i : in) {
      if (Under(i.resolved, dir)) {
        throw core::InputError(
            tree.path, 0, tree.option,
            fmt::format("the input {} lies inside the output directory '{}', whose files this "
                        "command rewrites (choose another output directory)",
                        Name(i.named), dir));
      }
    }
  }
}

void CheckDistinctInputs(const std::vector<NamedPath>& first, const std::vector<NamedPath>& second,
                         const std::string& why) {
  for (const NamedPath& a : first) {
    if (a.path.empty()) continue;
    const Resolved ra = Resolve(a);
    for (const NamedPath& b : second) {
      if (b.path.empty() || !SameFile(ra, Resolve(b))) continue;
      throw core::InputError(a.path, 0, a.option,
                             fmt::format("the same file as {}; {}", Name(b), why));
    }
  }
}

void CheckIdentificationLogs(const std::vector<NamedPath>& validation,
                             const std::vector<NamedPath>& estimation) {
  const std::string not_held_out =
      "a validation on the log the fit was made on validates nothing (give a held-out log)";
  CheckDistinctInputs(validation, estimation, not_held_out);
  for (const NamedPath& v : validation) {
    for (const NamedPath& e : estimation) {
      if (!SameBytes(v, e)) continue;
      throw core::InputError(
          v.path, 0, v.option,
          fmt::format("the same bytes as {} (a copy of it); {}", Name(e), not_held_out));
    }
  }
  const std::string twice =
      "a recording given twice counts twice (its information doubles, and its intervals "
      "narrow, by a factor sqrt(2) where no prior acts): give each log once";
  for (std::size_t j = 1; j < estimation.size(); ++j) {
    CheckDistinctInputs({estimation[j]},
                        {estimation.begin(), estimation.begin() + static_cast<std::ptrdiff_t>(j)},
                        twice);
    for (std::size_t i = 0; i < j; ++i) {
      if (!SameBytes(estimation[j], estimation[i])) continue;
      throw core::InputError(
          estimation[j].path, 0, estimation[j].option,
          fmt::format("the same bytes as {} (a copy of it); {}", Name(estimation[i]), twice));
    }
  }
}

}  // namespace ninatune::app
