// Contact history export and import (System::contactHistory, restoreContactHistory): the
// state a restart needs beyond positions and velocities. Pairs are keyed by gid, so the
// records survive any reordering of the particle arrays and any rebuild of the lists.
#include "dem/system.hpp"

#include <unordered_map>

namespace thermalDEM {

std::vector<System::ContactRecord> System::contactHistory() const
{
    std::vector<ContactRecord> out;
    for (std::size_t i = 0; i < p_.nOwned; ++i)
    {
        for (const HistoryRecord& h : nl_.history(i))
        {
            out.push_back({p_.gid[i], ContactRecord::pair, h.partnerGid, 0, h.state});
        }
        auto walls = [&](const WallList& L, int kind)
        {
            if (L.start.size() <= i + 1) return;
            for (std::uint32_t e = L.start[i]; e < L.start[i + 1]; ++e)
            {
                if (L.state[e].vn0 == 0) continue;
                out.push_back({p_.gid[i], kind, std::int64_t(L.wall[e]),
                               kind == ContactRecord::triangle ? int(L.tri[e]) : 0, L.state[e]});
            }
        };
        walls(planeList_, ContactRecord::plane);
        walls(triList_, ContactRecord::triangle);
    }
    return out;
}

std::size_t System::restoreContactHistory(const std::vector<ContactRecord>& records)
{
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < p_.nOwned; ++i) index[p_.gid[i]] = i;

    std::unordered_map<std::size_t, std::vector<HistoryRecord>> pairs;
    std::size_t restored = 0;
    for (const ContactRecord& r : records)
    {
        auto it = index.find(r.gid);
        if (it == index.end()) continue;
        const std::size_t i = it->second;
        if (r.kind == ContactRecord::pair)
        {
            pairs[i].push_back({r.other, r.state});
            continue;
        }
        WallList& L = r.kind == ContactRecord::plane ? planeList_ : triList_;
        if (L.start.size() <= i + 1) continue;
        for (std::uint32_t e = L.start[i]; e < L.start[i + 1]; ++e)
        {
            if (std::int64_t(L.wall[e]) == r.other
             && (r.kind == ContactRecord::plane || int(L.tri[e]) == r.tri))
            {
                L.state[e] = r.state;
                ++restored;
            }
        }
    }
    for (auto& [i, h] : pairs)
    {
        nl_.restore(i, h, p_);
        restored += h.size();
    }
    return restored;
}

} // namespace thermalDEM
