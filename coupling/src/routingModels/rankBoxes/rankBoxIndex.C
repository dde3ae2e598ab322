/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "rankBoxIndex.H"

Foam::rankBoxIndex::rankBoxIndex(const treeBoundBoxList& boxes)
:
    boxes_(boxes),
    bounds_(),
    nBins_(1),
    binSize_(Zero)
{
    for (const treeBoundBox& bb : boxes_)
    {
        if (bb.valid())
        {
            bounds_.add(bb);
        }
    }
    if (!bounds_.valid())
    {
        return;     // no rank has cells
    }

    // About four bins per box, as cubic as the union allows
    const vector span(bounds_.span());
    const scalar binVolume =
        max(span.x(), SMALL)*max(span.y(), SMALL)*max(span.z(), SMALL)
       /(4*boxes_.size());
    const scalar h = cbrt(binVolume);
    for (direction c = 0; c < 3; ++c)
    {
        nBins_[c] = max(label(1), min(label(span[c]/h + 0.5), label(1000)));
        binSize_[c] = max(span[c], SMALL)/nBins_[c];
    }

    List<DynamicList<label>> bins(nBins_[0]*nBins_[1]*nBins_[2]);
    forAll(boxes_, proci)
    {
        const treeBoundBox& bb = boxes_[proci];
        if (!bb.valid())
        {
            continue;
        }
        FixedList<label, 3> lo, hi;
        for (direction c = 0; c < 3; ++c)
        {
            lo[c] = max(label(0), label((bb.min()[c] - bounds_.min()[c])/binSize_[c]));
            hi[c] = min(nBins_[c] - 1, label((bb.max()[c] - bounds_.min()[c])/binSize_[c]));
        }
        for (label k = lo[2]; k <= hi[2]; ++k)
        {
            for (label j = lo[1]; j <= hi[1]; ++j)
            {
                for (label i = lo[0]; i <= hi[0]; ++i)
                {
                    bins[i + nBins_[0]*(j + nBins_[1]*k)].append(proci);
                }
            }
        }
    }
    bins_.setSize(bins.size());
    forAll(bins, b)
    {
        bins_[b].transfer(bins[b]);
    }
}


Foam::label Foam::rankBoxIndex::bin(const point& x) const
{
    FixedList<label, 3> ijk;
    for (direction c = 0; c < 3; ++c)
    {
        ijk[c] = min
        (
            nBins_[c] - 1,
            max(label(0), label((x[c] - bounds_.min()[c])/binSize_[c]))
        );
    }
    return ijk[0] + nBins_[0]*(ijk[1] + nBins_[1]*ijk[2]);
}


void Foam::rankBoxIndex::find(const point& x, DynamicList<label>& ranks) const
{
    if (!bounds_.valid() || !bounds_.contains(x))
    {
        return;
    }
    for (const label proci : bins_[bin(x)])
    {
        if (boxes_[proci].contains(x))
        {
            ranks.append(proci);
        }
    }
}
