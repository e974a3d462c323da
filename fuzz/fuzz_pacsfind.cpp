// SPDX-License-Identifier: MIT
// Feeds arbitrary values, as a server may send them in C-FIND response identifiers, to the code that turns responses
// into the Query/Retrieve dialog's rows (PacsFindResponse::study and ::series); fuzz/pacsfindfuzzinput.h says how the
// bytes become a dataset. A dropped response is the expected answer to garbage; a crash, leak or sanitizer report is
// a bug, and so is a row with a UID that could name a path outside the cache or a text longer than rows promise.
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "fuzzinput.h"
#include "pacsfindfuzzinput.h"

#include "core/pacs/pacsfindresponse.h"

#include "dcmtk/dcmdata/dctk.h"
#include "dcmtk/oflog/oflog.h"

#include <cstdlib>

namespace {

void checkText(const QString &s)
{
    if (s.size() > palpate::PacsFindResponse::kMaxTextLength)
        std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    palpate::fuzz::quietLogging();
    static const bool quietDcmtk = [] {
        OFLog::configure(OFLogger::FATAL_LOG_LEVEL); // DCMTK would warn about every malformed element
        return true;
    }();
    (void)quietDcmtk;
    DcmDataset ds;
    palpate::fuzz::decodePacsFindInput(data, size, ds);
    for (int level = 0; level < 2; ++level) {
        DcmDataset copy(ds); // each reader may convert the character set in place
        if (level == 0) {
            if (const std::optional<palpate::PacsStudy> s = palpate::PacsFindResponse::study(copy)) {
                if (!palpate::PacsFindResponse::isValidUid(s->studyUid))
                    std::abort();
                for (const QString *t : { &s->patientName, &s->patientId, &s->studyDate, &s->studyTime,
                         &s->studyDescription, &s->accessionNumber, &s->modalitiesInStudy })
                    checkText(*t);
            }
        } else if (const std::optional<palpate::PacsSeries> s = palpate::PacsFindResponse::series(copy)) {
            if (!palpate::PacsFindResponse::isValidUid(s->seriesUid) || s->instances < -1)
                std::abort();
            for (const QString *t : { &s->modality, &s->seriesDescription, &s->seriesNumber })
                checkText(*t);
        }
    }
    return 0;
}
