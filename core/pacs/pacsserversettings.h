// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsserver.h"

#include <QList>

class QSettings;

namespace palpate {

// The configured DICOM servers, kept in QSettings as the array "pacs/servers". Entries that do not validate
// (hand-edited settings) are dropped on load rather than offered to a query that would fail.
namespace PacsServerSettings {

QList<PacsServer> load();
void save(const QList<PacsServer> &servers);
QList<PacsServer> load(QSettings &settings);
void save(QSettings &settings, const QList<PacsServer> &servers);

} // namespace PacsServerSettings

} // namespace palpate
