// SPDX-License-Identifier: MIT
#pragma once

// The PACS C-FIND harness's input: records of [attribute index][length, 2 bytes little endian][value bytes], each
// put into a DcmDataset as the attribute's string value, whatever the bytes are (binary junk, NULs, backslashes,
// overlong, a bogus character set). So the harness reaches the code that turns identifiers into rows with any
// values, instead of spending itself in DCMTK's stream parser, which allocates an element's claimed length before
// reading it (a 3 GB malloc on the first minute of fuzzing raw bytes). Header-only: used by fuzz/fuzz_pacsfind.cpp
// and by tests/unit/tst_pacsfindresponse.cpp, which writes the seeds.
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "dcmtk/dcmdata/dctk.h"

#include <QByteArray>

#include <array>
#include <cstddef>
#include <cstdint>

namespace palpate::fuzz {

inline const std::array<DcmTagKey, 18> &pacsFindAttributes()
{
    static const std::array<DcmTagKey, 18> tags = { DCM_SpecificCharacterSet, DCM_QueryRetrieveLevel,
        DCM_StudyInstanceUID, DCM_SeriesInstanceUID, DCM_PatientName, DCM_PatientID, DCM_StudyDate, DCM_StudyTime,
        DCM_StudyDescription, DCM_AccessionNumber, DCM_ModalitiesInStudy, DCM_Modality, DCM_SeriesDescription,
        DCM_SeriesNumber, DCM_NumberOfSeriesRelatedInstances, DCM_RetrieveAETitle, DCM_InstitutionName,
        DCM_ReferringPhysicianName };
    return tags;
}

inline void decodePacsFindInput(const std::uint8_t *data, std::size_t size, DcmDataset &ds)
{
    std::size_t i = 0;
    while (i + 3 <= size) {
        const DcmTagKey &tag = pacsFindAttributes()[data[i] % pacsFindAttributes().size()];
        const std::size_t length = std::min<std::size_t>(data[i + 1] | (std::size_t(data[i + 2]) << 8), size - i - 3);
        ds.putAndInsertOFStringArray(tag, OFString(reinterpret_cast<const char *>(data + i + 3), length));
        i += 3 + length;
    }
}

// The inverse, for seeds: every attribute of the table that ds holds, as a record.
inline QByteArray encodePacsFindInput(DcmDataset &ds)
{
    QByteArray out;
    for (std::size_t t = 0; t < pacsFindAttributes().size(); ++t) {
        OFString value;
        if (ds.findAndGetOFStringArray(pacsFindAttributes()[t], value).bad())
            continue;
        const std::size_t length = std::min<std::size_t>(value.length(), 0xffff);
        out.append(char(t));
        out.append(char(length & 0xff));
        out.append(char(length >> 8));
        out.append(value.c_str(), qsizetype(length));
    }
    return out;
}

} // namespace palpate::fuzz
