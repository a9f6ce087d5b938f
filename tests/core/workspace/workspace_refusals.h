#pragma once
/// \file Data-driven refusal tests of workspace files: each row sets one field (a JSON pointer)
/// to a bad value and names the message expected ("lab.json: field '...' must be ...").
#include "core/common/error.h"

#include <QString>
#include <QTest>

#include <nlohmann/json.hpp>

#include <string>

namespace workspacetest {

/// The message of the InputError `f` throws ("" if none).
template <typename F> QString inputErrorOf(F f)
{
    try {
        f();
    } catch (const ardrone::InputError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

/// In a _data function: the columns pointer, value (JSON text) and expected (part of the message).
inline void addRefusalColumns()
{
    QTest::addColumn<QString>("pointer");
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("expected");
}

inline void addRefusalRow(const char* name, const char* pointer, const char* value,
                          const char* expected)
{
    QTest::newRow(name) << QString::fromLatin1(pointer) << QString::fromUtf8(value)
                        << QString::fromUtf8(expected);
}

/// In the test function: the row's value at `prefix` + its pointer in `document`, then `read`
/// must refuse it with a message starting "lab.json: " and containing the expected text.
template <typename Read>
void checkRefusal(nlohmann::json document, const std::string& prefix, Read read)
{
    QFETCH(QString, pointer);
    QFETCH(QString, value);
    QFETCH(QString, expected);
    document[nlohmann::json::json_pointer(prefix + pointer.toStdString())] =
        nlohmann::json::parse(value.toStdString());
    const QString message = inputErrorOf([&] { read(document); });
    QVERIFY2(message.startsWith(QStringLiteral("lab.json: ")), qPrintable(message));
    QVERIFY2(message.contains(expected), qPrintable(message));
}

} // namespace workspacetest
