// SPDX-License-Identifier: MIT
#pragma once

// Internal to core/pacs: the identifiers Palpate sends (study-root information model, PS3.4 C.6.2).
#include "core/pacs/pacsquery.h"

class DcmDataset;

namespace palpate::PacsQueryKeys {

// STUDY level: the user's matching keys plus the return keys a study row shows. Asks for UTF-8 answers.
void study(DcmDataset &keys, const PacsQuery &query);
// SERIES level under one study (seriesUid empty: every series) with the return keys a series row shows.
void series(DcmDataset &keys, const QString &studyUid, const QString &seriesUid = {});
// C-GET / C-MOVE of one series.
void retrieveSeries(DcmDataset &keys, const QString &studyUid, const QString &seriesUid);

} // namespace palpate::PacsQueryKeys
