// SPDX-License-Identifier: MIT
#pragma once

// Small typed accessors over DCMTK items, shared by the DICOM header reader and the pixel loaders.
// Include only after "dcmtk/config/osconfig.h".

#include "dcmtk/dcmdata/dcdeftag.h"
#include "dcmtk/dcmdata/dcitem.h"
#include "dcmtk/dcmdata/dcsequen.h"

#include <QString>

#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace palpate {

inline QString dicomString(DcmItem *item, const DcmTagKey &tag)
{
    OFString v;
    if (!item || item->findAndGetOFString(tag, v).bad())
        return {};
    return QString::fromLatin1(v.c_str()).trimmed();
}

inline std::optional<int> dicomInt(DcmItem *item, const DcmTagKey &tag)
{
    OFString v;
    if (!item || item->findAndGetOFString(tag, v).bad())
        return std::nullopt;
    bool ok = false;
    const double d = QString::fromLatin1(v.c_str()).trimmed().toDouble(&ok); // IS, US and SL all read as text
    if (!ok || !std::isfinite(d) || std::abs(d) > 2e9)
        return std::nullopt;
    return int(d);
}

inline std::optional<double> dicomDouble(DcmItem *item, const DcmTagKey &tag, unsigned long pos = 0)
{
    Float64 v = 0;
    if (!item || item->findAndGetFloat64(tag, v, pos).bad() || !std::isfinite(v))
        return std::nullopt;
    return double(v);
}

inline std::vector<double> dicomDoubles(DcmItem *item, const DcmTagKey &tag)
{
    std::vector<double> out;
    DcmElement *e = nullptr;
    if (!item || item->findAndGetElement(tag, e).bad() || !e)
        return out;
    const unsigned long n = e->getVM();
    for (unsigned long i = 0; i < n; ++i) {
        Float64 v = 0;
        if (e->getFloat64(v, i).bad() || !std::isfinite(v))
            return {};
        out.push_back(v);
    }
    return out;
}

template<std::size_t N> std::optional<std::array<double, N>> dicomVector(DcmItem *item, const DcmTagKey &tag)
{
    std::array<double, N> a {};
    for (std::size_t i = 0; i < N; ++i) {
        const auto v = dicomDouble(item, tag, i);
        if (!v)
            return std::nullopt;
        a[i] = *v;
    }
    return a;
}

inline DcmItem *dicomSequenceItem(DcmItem *item, const DcmTagKey &seq, unsigned long index)
{
    DcmItem *out = nullptr;
    if (!item || item->findAndGetSequenceItem(seq, out, long(index)).bad())
        return nullptr;
    return out;
}

// Enhanced multi-frame: a per-frame functional group overrides the shared one (PS3.3 C.7.6.16).
template<std::size_t N>
std::optional<std::array<double, N>> functionalGroupVector(
    DcmItem *perFrame, DcmItem *shared, const DcmTagKey &macro, const DcmTagKey &tag)
{
    if (auto v = dicomVector<N>(dicomSequenceItem(perFrame, macro, 0), tag))
        return v;
    return dicomVector<N>(dicomSequenceItem(shared, macro, 0), tag);
}

} // namespace palpate

class DcmDataset;
class DcmMetaInfo;
class DcmFileFormat;
class OFCondition;

namespace palpate {
struct DicomHeader;
// Fills the header fields from an already loaded dataset (the scanner and the pixel loaders share this).
void fillDicomHeader(DcmDataset *ds, DcmMetaInfo *meta, DicomHeader &h);
// loadFile with a fallback for preamble-less datasets whose syntax DCMTK's auto-detection gets wrong.
OFCondition loadDicomFileFormat(DcmFileFormat &ff, const QString &path, Uint32 maxReadLength);
} // namespace palpate
