#include "widgets/plot/export_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <utility>

namespace ardrone::widgets {

namespace {
constexpr int kMinExportSizePx = 50;
constexpr int kMaxExportSizePx = 10000;
constexpr double kMaxPngScale = 8.0;
/// Common figure size for a report column [px].
constexpr int kDefaultWidthPx = 800;
constexpr int kDefaultHeightPx = 500;
/// The file name field shows this many characters of a path.
constexpr int kPathFieldChars = 64;

/// The formats in the order of the format box (CSV last, where offered).
enum FormatIndex { PngIndex, PdfIndex, SvgIndex, CsvIndex };
const char* const kSuffixes[] = {"png", "pdf", "svg", "csv"};
/// Words of the figure title kept in the suggested file name.
constexpr int kMaxFileNameWords = 6;

/// Remembered between exports (QSettings).
const char* const kFolderKey = "export/folder";
const char* const kLightBackgroundKey = "export/lightBackground";

QString rememberedFolder()
{
    const QString folder = QSettings().value(kFolderKey).toString();
    return !folder.isEmpty() && QFileInfo(folder).isDir() ? folder : QDir::currentPath();
}
} // namespace

ExportDialog::ExportDialog(const QString& baseName, QSize currentSize, QWidget* parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Export figure"));
    auto* layout = new QVBoxLayout(this);

    // The name on its own line across the dialog: a long folder does not hide it.
    m_path = new QLineEdit(
        QDir(rememberedFolder()).filePath(baseName + '.' + QLatin1String(kSuffixes[PngIndex])),
        this);
    m_path->setObjectName(QStringLiteral("exportPath"));
    m_path->setToolTip(tr("File to write; the suffix (.png, .pdf, .svg) sets the format"));
    m_path->setMinimumWidth(m_path->fontMetrics().averageCharWidth() * kPathFieldChars);
    auto* pathLabel = new QLabel(tr("&File:"), this);
    pathLabel->setBuddy(m_path);
    auto* browseButton = new QPushButton(tr("Browse…"), this);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(m_path, 1);
    pathRow->addWidget(browseButton);
    layout->addWidget(pathLabel);
    layout->addLayout(pathRow);

    auto* form = new QFormLayout;
    m_format = new QComboBox(this);
    m_format->addItem(tr("PNG (raster)"));
    m_format->addItem(tr("PDF (vector)"));
    m_format->addItem(tr("SVG (vector)"));
    m_format->setToolTip(tr("PNG for slides and quick looks; PDF or SVG stay sharp at any zoom "
                            "in a report"));
    form->addRow(tr("Format:"), m_format);

    m_width = new QSpinBox(this);
    m_width->setRange(kMinExportSizePx, kMaxExportSizePx);
    m_width->setSuffix(tr(" px"));
    m_width->setValue(currentSize.width() > kMinExportSizePx ? currentSize.width()
                                                             : kDefaultWidthPx);
    m_height = new QSpinBox(this);
    m_height->setRange(kMinExportSizePx, kMaxExportSizePx);
    m_height->setSuffix(tr(" px"));
    m_height->setValue(currentSize.height() > kMinExportSizePx ? currentSize.height()
                                                               : kDefaultHeightPx);
    form->addRow(tr("Width:"), m_width);
    form->addRow(tr("Height:"), m_height);

    m_scale = new QDoubleSpinBox(this);
    m_scale->setRange(1.0, kMaxPngScale);
    m_scale->setSingleStep(0.5);
    m_scale->setValue(2.0);
    form->addRow(tr("PNG scale:"), m_scale);

    m_background = new QComboBox(this);
    m_background->setObjectName(QStringLiteral("exportBackground"));
    m_background->addItem(tr("Light (for print)"), true);
    m_background->addItem(tr("Current theme"), false);
    m_background->setCurrentIndex(QSettings().value(kLightBackgroundKey, true).toBool() ? 0 : 1);
    form->addRow(tr("Background:"), m_background);
    layout->addLayout(form);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
    m_okButton = buttons->button(QDialogButtonBox::Save);
    layout->addWidget(buttons);

    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(browseButton, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(m_format, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &ExportDialog::formatChanged);
    connect(m_path, &QLineEdit::textChanged, this, &ExportDialog::updateOkButton);
    connect(m_path, &QLineEdit::textEdited, this, &ExportDialog::pathEdited);
    updateControls();
}

void ExportDialog::offerCsv(bool chosen)
{
    if (m_format->count() <= CsvIndex) {
        m_format->addItem(tr("CSV (plotted data)"));
        setWindowTitle(tr("Export figure or data"));
        m_path->setToolTip(tr("File to write; the suffix (.png, .pdf, .svg, .csv) sets the "
                              "format"));
    }
    if (chosen)
        m_format->setCurrentIndex(CsvIndex);
}

QString ExportDialog::suggestedBaseName(const QString& figureTitle)
{
    QStringList words = figureTitle.toLower().split(
        QRegularExpression(QStringLiteral("[^a-z0-9]+")), Qt::SkipEmptyParts);
    while (words.size() > kMaxFileNameWords)
        words.removeLast();
    return words.isEmpty() ? QStringLiteral("figure") : words.join('-');
}

QString ExportDialog::fileNameFromParts(const QStringList& parts)
{
    static const QRegularExpression unsafe(QStringLiteral("[^a-z0-9._]+"));
    QStringList kept;
    for (const QString& part : parts) {
        QString safe = part.toLower().replace(unsafe, QStringLiteral("-"));
        while (safe.startsWith('-'))
            safe.remove(0, 1);
        while (safe.endsWith('-'))
            safe.chop(1);
        if (!safe.isEmpty())
            kept << safe;
    }
    return kept.isEmpty() ? QStringLiteral("figure") : kept.join('-');
}

int ExportDialog::formatOfPath(const QString& path) const
{
    const QString suffix = QFileInfo(path.trimmed()).suffix().toLower();
    for (int i = 0; i < m_format->count(); ++i)
        if (suffix == QLatin1String(kSuffixes[i]))
            return i;
    return -1;
}

void ExportDialog::pathEdited()
{
    const int index = formatOfPath(m_path->text());
    if (index >= 0 && index != m_format->currentIndex()) {
        const QSignalBlocker blocker(m_format); // keep the typed path as it is
        m_format->setCurrentIndex(index);
        updateControls();
    }
}

void ExportDialog::browse()
{
    QStringList filters = {tr("PNG image (*.png)"), tr("PDF document (*.pdf)"),
                           tr("SVG drawing (*.svg)"), tr("CSV data (*.csv)")};
    filters = filters.mid(0, m_format->count());
    QString selected = filters.value(m_format->currentIndex());
    // The replace question comes once, when the dialog is accepted.
    const QString path = QFileDialog::getSaveFileName(this, windowTitle(), m_path->text(),
                                                      filters.join(QStringLiteral(";;")), &selected,
                                                      QFileDialog::DontConfirmOverwrite);
    if (path.isEmpty())
        return;
    m_path->setText(path);
    const int index = formatOfPath(path);
    if (index >= 0)
        m_format->setCurrentIndex(index);
}

void ExportDialog::formatChanged()
{
    const int index = m_format->currentIndex();
    QFileInfo info(m_path->text());
    m_path->setText(
        info.dir().filePath(info.completeBaseName() + '.' + QLatin1String(kSuffixes[index])));
    updateControls();
}

void ExportDialog::updateControls()
{
    const int index = m_format->currentIndex();
    const bool picture = index != CsvIndex;
    const QString dataOnly = tr("CSV holds the plotted numbers only: size, scale and background "
                                "are for pictures");
    m_width->setEnabled(picture);
    m_height->setEnabled(picture);
    m_background->setEnabled(picture);
    m_scale->setEnabled(index == PngIndex);
    m_width->setToolTip(picture ? tr("Figure width [px] (PDF: points at 96 dpi)") : dataOnly);
    m_height->setToolTip(picture ? tr("Figure height [px] (PDF: points at 96 dpi)") : dataOnly);
    m_background->setToolTip(picture ? tr("Light: the light theme's colours on white whatever "
                                          "the screen shows (for print and reports); current "
                                          "theme: as on screen")
                                     : dataOnly);
    m_scale->setToolTip(!picture            ? dataOnly
                        : index == PngIndex ? tr("Pixels per screen pixel (2 gives a sharp print)")
                                            : tr("PNG only: PDF and SVG are vector drawings, sharp "
                                                 "at any size"));
}

void ExportDialog::updateOkButton()
{
    m_okButton->setEnabled(!m_path->text().trimmed().isEmpty());
}

std::function<bool(QWidget*, const QString&)>& ExportDialog::replaceQuestion()
{
    static std::function<bool(QWidget*, const QString&)> question = [](QWidget* parent,
                                                                       const QString& path) {
        const QFileInfo existing(path);
        return QMessageBox::question(
                   parent, tr("Replace the file?"),
                   tr("%1 already exists (written %2).\nReplace it with this figure?")
                       .arg(existing.fileName(),
                            QLocale().toString(existing.lastModified(), QLocale::ShortFormat)),
                   QMessageBox::Yes | QMessageBox::No, QMessageBox::No) == QMessageBox::Yes;
    };
    return question;
}

void ExportDialog::setReplaceQuestion(std::function<bool(QWidget*, const QString&)> question)
{
    replaceQuestion() = std::move(question);
}

void ExportDialog::accept()
{
    // An export never replaces an earlier one without asking (No: back to the dialog).
    if (QFileInfo::exists(filePath()) && !replaceQuestion()(this, filePath()))
        return;
    QSettings settings;
    settings.setValue(kFolderKey, QFileInfo(filePath()).absolutePath());
    if (!csvChosen())
        settings.setValue(kLightBackgroundKey, m_background->currentData().toBool());
    QDialog::accept();
}

QString ExportDialog::filePath() const
{
    QString path = m_path->text().trimmed();
    const QString wanted = QLatin1String(kSuffixes[m_format->currentIndex()]);
    if (QFileInfo(path).suffix().toLower() != wanted)
        path += '.' + wanted;
    return path;
}

bool ExportDialog::csvChosen() const
{
    return m_format->currentIndex() == CsvIndex;
}

ExportOptions ExportDialog::options() const
{
    ExportOptions options;
    options.width = m_width->value();
    options.height = m_height->value();
    options.scale = m_format->currentIndex() == PngIndex ? m_scale->value() : 1.0;
    options.lightTheme = m_background->currentData().toBool();
    return options;
}

} // namespace ardrone::widgets
