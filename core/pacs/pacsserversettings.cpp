// SPDX-License-Identifier: MIT
#include "core/pacs/pacsserversettings.h"

#include <QSettings>

namespace palpate::PacsServerSettings {

QList<PacsServer> load()
{
    QSettings s;
    return load(s);
}

void save(const QList<PacsServer> &servers)
{
    QSettings s;
    save(s, servers);
}

QList<PacsServer> load(QSettings &s)
{
    QList<PacsServer> out;
    const PacsServer d;
    const int n = s.beginReadArray(QStringLiteral("pacs/servers"));
    for (int i = 0; i < n; ++i) {
        s.setArrayIndex(i);
        PacsServer p;
        p.name = s.value(QStringLiteral("name")).toString();
        p.calledAeTitle = s.value(QStringLiteral("calledAeTitle")).toString();
        p.host = s.value(QStringLiteral("host")).toString();
        p.port = s.value(QStringLiteral("port"), d.port).toInt();
        p.callingAeTitle = s.value(QStringLiteral("callingAeTitle"), d.callingAeTitle).toString();
        p.retrieveMethod = s.value(QStringLiteral("retrieve")).toString() == u"move" ? PacsServer::RetrieveMethod::Move
                                                                                     : PacsServer::RetrieveMethod::Get;
        p.moveAeTitle = s.value(QStringLiteral("moveAeTitle"), d.moveAeTitle).toString();
        p.movePort = s.value(QStringLiteral("movePort"), d.movePort).toInt();
        if (p.validationError().isEmpty())
            out.append(p);
    }
    s.endArray();
    return out;
}

void save(QSettings &s, const QList<PacsServer> &servers)
{
    s.remove(QStringLiteral("pacs/servers"));
    s.beginWriteArray(QStringLiteral("pacs/servers"), int(servers.size()));
    for (int i = 0; i < servers.size(); ++i) {
        const PacsServer &p = servers[i];
        s.setArrayIndex(i);
        s.setValue(QStringLiteral("name"), p.name);
        s.setValue(QStringLiteral("calledAeTitle"), p.calledAeTitle);
        s.setValue(QStringLiteral("host"), p.host);
        s.setValue(QStringLiteral("port"), p.port);
        s.setValue(QStringLiteral("callingAeTitle"), p.callingAeTitle);
        s.setValue(QStringLiteral("retrieve"),
            p.retrieveMethod == PacsServer::RetrieveMethod::Move ? QStringLiteral("move") : QStringLiteral("get"));
        s.setValue(QStringLiteral("moveAeTitle"), p.moveAeTitle);
        s.setValue(QStringLiteral("movePort"), p.movePort);
    }
    s.endArray();
}

} // namespace palpate::PacsServerSettings
