#pragma once
// Where the minimum and the maximum of a column lie, for every block of kBlock rows, every pair
// of blocks, every pair of pairs and so on: the extremes of any row range then take O(log n)
// lookups instead of a scan of the range. This is what lets a plot of the whole hour be decimated
// at a cost proportional to its pixel columns, not to its rows (see decimatePerColumn).
//
// Indices, not values, are kept, so the answer is exactly what a scan would find: the first row
// holding the minimum and the first holding the maximum, NaN rows left out. About 1 byte per row
// (0.5 for the blocks, as much again for the levels above), next to the 8 of the column itself.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace finlab {

class MinMaxPyramid {
public:
    static constexpr std::size_t kBlock = 16;
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

    struct Extremes {
        std::size_t i_min = npos, i_max = npos;  // npos when every row of the range is NaN
    };

    // Indexes the blocks of `y` completed since the last call (y only grows, rows never change).
    void update(const std::vector<double>& y);
    void clear() { levels_.clear(); }
    std::size_t indexedRows() const { return levels_.empty() ? 0 : levels_.front().size() * kBlock; }

    // Extremes of y over rows [first, last): the indexed blocks through the levels, the rest
    // (range ends inside a block, rows not yet indexed) scanned.
    Extremes extremes(const std::vector<double>& y, std::size_t first, std::size_t last) const;

private:
    // Row indices as 32 bits (4e9 rows, more than a year at 100 Hz) to halve the memory.
    struct Entry {
        std::uint32_t i_min, i_max;
    };
    static constexpr std::uint32_t kNone = UINT32_MAX;

    std::vector<std::vector<Entry>> levels_;  // level k: blocks of kBlock << k rows
};

}  // namespace finlab
