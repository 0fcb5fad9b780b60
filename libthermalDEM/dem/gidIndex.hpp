// gid -> index in a list of gids (the list of an earlier neighbour or wall list build): a
// dense table when the gids are compact, a hash map otherwise. Used to carry contact history
// over a list rebuild.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace thermalDEM {

class GidIndex
{
public:
    explicit GidIndex(const std::vector<std::int64_t>& gids)
    {
        std::int64_t mx = -1;
        for (auto g : gids) mx = std::max(mx, g);
        dense_ = mx < 4 * std::int64_t(gids.size()) + 1024;
        if (dense_)
        {
            table_.assign(std::size_t(mx + 1), -1);
            for (std::size_t k = 0; k < gids.size(); ++k) if (gids[k] >= 0) table_[gids[k]] = long(k);
        }
        else
        {
            map_.reserve(2 * gids.size());
            for (std::size_t k = 0; k < gids.size(); ++k) map_.emplace(gids[k], long(k));
        }
    }
    // index of g, -1 if absent
    long find(std::int64_t g) const
    {
        if (dense_) return g >= 0 && g < std::int64_t(table_.size()) ? table_[g] : -1;
        auto it = map_.find(g);
        return it == map_.end() ? -1 : it->second;
    }
private:
    bool dense_ = true;
    std::vector<long> table_;
    std::unordered_map<std::int64_t, long> map_;
};

} // namespace thermalDEM
