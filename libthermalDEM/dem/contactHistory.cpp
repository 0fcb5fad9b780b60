#include "thermalDEM/dem/contactHistory.hpp"

#include <unordered_map>

namespace thermalDEM {

std::vector<ContactRecord> exportHistory(const Particles& p, const NeighbourList& nl,
                                         const WallContacts& walls)
{
    std::vector<ContactRecord> out;
    for (std::size_t i = 0; i < p.nOwned; ++i)
    {
        for (const HistoryRecord& h : nl.history(i))
        {
            out.push_back({p.gid[i], ContactRecord::pair, h.partnerGid, 0, h.state});
        }
        auto add = [&](const WallList& L, int kind)
        {
            if (L.start.size() <= i + 1) return;
            for (std::uint32_t e = L.start[i]; e < L.start[i + 1]; ++e)
            {
                if (L.state[e].vn0 == 0) continue;
                out.push_back({p.gid[i], kind, std::int64_t(L.wall[e]),
                               kind == ContactRecord::triangle ? int(L.tri[e]) : 0, L.state[e]});
            }
        };
        add(walls.planes(), ContactRecord::plane);
        add(walls.triangles(), ContactRecord::triangle);
    }
    return out;
}

std::size_t importHistory(const std::vector<ContactRecord>& records, const Particles& p,
                          NeighbourList& nl, WallContacts& walls)
{
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < p.nOwned; ++i) index[p.gid[i]] = i;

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
        WallList& L = r.kind == ContactRecord::plane ? walls.planes() : walls.triangles();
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
        nl.restore(i, h, p);
        restored += h.size();
    }
    return restored;
}

} // namespace thermalDEM
