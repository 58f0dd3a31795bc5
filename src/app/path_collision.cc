#include "src/app/path_collision.h"

#include <fmt/format.h>

#include <filesystem>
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

void CheckValidationLogsAreHeldOut(const std::vector<NamedPath>& validation,
                                   const std::vector<NamedPath>& estimation) {
  CheckDistinctInputs(validation, estimation,
                      "a validation on the log the fit was made on validates nothing (give a "
                      "held-out log)");
}

}  // namespace ninatune::app
