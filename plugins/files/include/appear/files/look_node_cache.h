#pragma once

#include <optional>
#include <string>

#include <appear/manifold/look_table.h>

namespace appear::files {

// The nodes of look tables kept between processes, so a repeat `ocio apply --quality table` does
// not evaluate again what an earlier run did. One file per look (its cache id, which names the
// manifold's contents and every parameter exactly) in the folder $APPEAR_CACHE_DIR, else
// $XDG_CACHE_HOME/appear/look-nodes, else $HOME/.cache/appear/look-nodes. A cache never fails a
// run: a missing, damaged or foreign file reads as nothing, a write that fails is skipped, and
// the table checks what it takes (PackedLookTable::adoptNodes). Deleting the folder is safe.
class LookNodeCache {
  public:
    // The cache in its usual folder; disabled (reads nothing, writes nothing) when `enabled` is
    // false or no folder can be named.
    explicit LookNodeCache(bool enabled = true);
    // The cache in `folder` (tests).
    static LookNodeCache inFolder(std::string folder);

    bool enabled() const { return !m_folder.empty(); }
    const std::string& folder() const { return m_folder; }
    // The file that holds the nodes of `cacheId`.
    std::string fileFor(const std::string& cacheId) const;
    // The nodes kept for `cacheId`, or nothing.
    std::optional<LookTableNodes> read(const std::string& cacheId) const;
    // Keeps `nodes` for `cacheId` (atomically: readers see the old file or the new one); false if
    // the write failed.
    bool write(const std::string& cacheId, const LookTableNodes& nodes) const;

  private:
    std::string m_folder;
};

}  // namespace appear::files
