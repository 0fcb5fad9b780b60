#include "ghostValues.H"

void Foam::exchangeGhostValues
(
    const std::vector<halo::neighbourDomain>& domains,
    std::vector<double>& v,
    int width,
    bool toGhosts,
    int tag
)
{
    // One direction over the neighbours: owner to ghosts (each owner's values, in its send
    // order, assigned to the ghosts, in their received order) or ghosts to owner (added).
    // Non-blocking point to point with the sizes both sides know from the last exchange.
    auto from = [&](const halo::neighbourDomain& d) -> const std::vector<std::size_t>&
        { return toGhosts ? d.send : d.ghost; };
    auto to = [&](const halo::neighbourDomain& d) -> const std::vector<std::size_t>&
        { return toGhosts ? d.ghost : d.send; };

    std::vector<List<scalar>> sendBuf(domains.size()), recvBuf(domains.size());
    const label start = UPstream::nRequests();
    for (std::size_t k = 0; k < domains.size(); ++k)
    {
        recvBuf[k].setSize(width*to(domains[k]).size());
        if (recvBuf[k].empty()) continue;
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, domains[k].proc,
            reinterpret_cast<char*>(recvBuf[k].data()), recvBuf[k].byteSize(), tag
        );
    }
    for (std::size_t k = 0; k < domains.size(); ++k)
    {
        List<scalar>& buf = sendBuf[k];
        buf.setSize(width*from(domains[k]).size());
        if (buf.empty()) continue;
        label m = 0;
        for (std::size_t i : from(domains[k]))
        {
            for (int c = 0; c < width; ++c) buf[m++] = v[width*i + c];
        }
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, domains[k].proc,
            reinterpret_cast<const char*>(buf.cdata()), buf.byteSize(), tag
        );
    }
    UPstream::waitRequests(start);
    for (std::size_t k = 0; k < domains.size(); ++k)
    {
        label m = 0;
        for (std::size_t i : to(domains[k]))
        {
            for (int c = 0; c < width; ++c, ++m)
            {
                double& x = v[width*i + c];
                x = toGhosts ? recvBuf[k][m] : x + recvBuf[k][m];
            }
        }
    }
}
