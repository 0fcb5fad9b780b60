// Templates of particleCellMap, included by particleCellMap.H

template<class Type>
std::vector<Type> Foam::particleCellMap::atParticles
(
    const GeometricField<Type, fvPatchField, volMesh>& f,
    std::size_t nOwned
) const
{
    // sum of weight x cell value over each particle's cells on this rank, owned and ghosts;
    // the ghosts' sums are added to their owners'
    constexpr int w = pTraits<Type>::nComponents;
    const std::size_t nAll = size();
    std::vector<double> v(w*nAll, 0.0);
    for (std::size_t i = 0; i < nAll; ++i)
    {
        Type s = Zero;
        for (std::size_t k = map_.offset[i]; k < map_.offset[i + 1]; ++k)
        {
            s += map_.weight[k]*f[map_.cell[k]];
        }
        for (int c = 0; c < w; ++c) v[w*i + c] = component(s, c);
    }
    halo_.sumFromGhosts(v, w);

    std::vector<Type> r(nOwned, Zero);
    for (std::size_t i = 0; i < nOwned; ++i)
    {
        for (int c = 0; c < w; ++c) setComponent(r[i], c) = v[w*i + c];
    }
    return r;
}


template<class Add>
void Foam::particleCellMap::deposit
(
    std::vector<double>& values,
    int width,
    const Add& add
) const
{
    halo_.copyToGhosts(values, width);
    const std::size_t nAll = size();
    for (std::size_t i = 0; i < nAll; ++i)
    {
        for (std::size_t k = map_.offset[i]; k < map_.offset[i + 1]; ++k)
        {
            add(label(map_.cell[k]), map_.weight[k], &values[width*i]);
        }
    }
}
