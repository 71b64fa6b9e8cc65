#include "plain_words.hpp"

#include <QCoreApplication>
#include <QRegularExpression>

namespace furstudio {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("PlainWords", text);
}

} // namespace

QString plainPresetProblem(const QString& detail)
{
    static const QRegularExpression unknownKey(QStringLiteral("unknown key '([^']*)'"));
    static const QRegularExpression syntax(QStringLiteral("line (\\d+), column (\\d+): JSON syntax error"));
    static const QRegularExpression range(
        QStringLiteral(": (/[^:\\s]*): [^:]* is outside the allowed range"));
    static const QRegularExpression texture(
        QStringLiteral(": (/textures/[a-zA-Z]+): .*(does not exist|cannot read)"));
    if (const QRegularExpressionMatch m = unknownKey.match(detail); m.hasMatch())
        return tr("This is not a Fur Studio preset (unknown key '%1').").arg(m.captured(1));
    if (const QRegularExpressionMatch m = syntax.match(detail); m.hasMatch())
        return tr("This file is not valid JSON (line %1, column %2).").arg(m.captured(1), m.captured(2));
    if (detail.contains(QStringLiteral("/format: expected \"fur-studio-preset\"")) ||
        detail.contains(QStringLiteral("/: expected an object")))
        return tr("This is not a Fur Studio preset.");
    if (detail.contains(QStringLiteral("cannot open the preset file")))
        return tr("The preset file cannot be read (it is missing, or not yours to read).");
    if (const QRegularExpressionMatch m = texture.match(detail); m.hasMatch())
        return tr("A texture the preset names cannot be read (%1).").arg(m.captured(1));
    if (const QRegularExpressionMatch m = range.match(detail); m.hasMatch())
        return tr("A value in this preset is outside what it may be (%1).").arg(m.captured(1));
    return tr("This preset cannot be used as it is.");
}

QString inPlainWords(const QString& sentence, const QString& detail)
{
    return sentence + QStringLiteral("\n\n") + tr("Details: %1").arg(detail);
}

} // namespace furstudio
