// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

#include <functional>

class QWidget;

namespace palpate {

// Drag and drop onto the main window: files and folders (a DICOM series) open as volumes, `.palpate` files as
// sessions. An event filter, so the window needs no drag handlers of its own.
class FileDropHandler : public QObject
{
    Q_OBJECT
public:
    using Opener = std::function<void(const QString &path)>;
    FileDropHandler(QWidget *target, Opener openVolume, Opener openSession);

    static bool isSessionPath(const QString &path);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    Opener m_openVolume;
    Opener m_openSession;
};

} // namespace palpate
