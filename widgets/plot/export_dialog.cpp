#include "widgets/plot/export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QSpinBox>

namespace ardrone::widgets {

namespace {
constexpr int kMinExportSizePx = 50;
constexpr int kMaxExportSizePx = 10000;
constexpr double kMaxPngScale = 8.0;
/// Common figure size for a report column [px].
constexpr int kDefaultWidthPx = 800;
constexpr int kDefaultHeightPx = 500;

const char* const kSuffixes[] = {"png", "pdf", "svg"};
/// Words of the figure title kept in the suggested file name.
constexpr int kMaxFileNameWords = 6;
} // namespace

ExportDialog::ExportDialog(const QString& figureTitle, QSize currentSize, QWidget* parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Export figure"));
    auto* form = new QFormLayout(this);

    m_path = new QLineEdit(
        QDir::current().filePath(suggestedBaseName(figureTitle) + QStringLiteral(".png")), this);
    m_path->setToolTip(tr("File to write; the suffix (.png, .pdf, .svg) sets the format"));
    auto* browseButton = new QPushButton(tr("Browse…"), this);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(m_path, 1);
    pathRow->addWidget(browseButton);
    form->addRow(tr("File:"), pathRow);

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
    m_width->setToolTip(tr("Figure width [px] (PDF: points at 96 dpi)"));
    m_height->setToolTip(tr("Figure height [px] (PDF: points at 96 dpi)"));
    form->addRow(tr("Width:"), m_width);
    form->addRow(tr("Height:"), m_height);

    m_scale = new QDoubleSpinBox(this);
    m_scale->setRange(1.0, kMaxPngScale);
    m_scale->setSingleStep(0.5);
    m_scale->setValue(2.0);
    m_scale->setToolTip(tr("PNG only: pixels per screen pixel (2 gives a sharp print)"));
    form->addRow(tr("PNG scale:"), m_scale);

    m_light = new QCheckBox(tr("White background (for reports)"), this);
    m_light->setChecked(true);
    m_light->setToolTip(tr("Draw the figure with the light theme's colours whatever the screen "
                           "theme"));
    form->addRow(QString(), m_light);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
    m_okButton = buttons->button(QDialogButtonBox::Save);
    form->addRow(buttons);

    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(browseButton, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(m_format, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &ExportDialog::formatChanged);
    connect(m_path, &QLineEdit::textChanged, this, &ExportDialog::updateOkButton);
    connect(m_path, &QLineEdit::textEdited, this, &ExportDialog::pathEdited);
}

QString ExportDialog::suggestedBaseName(const QString& figureTitle)
{
    QStringList words = figureTitle.toLower().split(
        QRegularExpression(QStringLiteral("[^a-z0-9]+")), Qt::SkipEmptyParts);
    while (words.size() > kMaxFileNameWords)
        words.removeLast();
    return words.isEmpty() ? QStringLiteral("figure") : words.join('-');
}

void ExportDialog::pathEdited()
{
    const QString suffix = QFileInfo(m_path->text().trimmed()).suffix().toLower();
    for (int i = 0; i < 3; ++i) {
        if (suffix == QLatin1String(kSuffixes[i]) && m_format->currentIndex() != i) {
            const QSignalBlocker blocker(m_format); // keep the typed path as it is
            m_format->setCurrentIndex(i);
            m_scale->setEnabled(i == 0);
        }
    }
}

void ExportDialog::browse()
{
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export figure"), m_path->text(),
        tr("PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)"));
    if (path.isEmpty())
        return;
    m_path->setText(path);
    const QString suffix = QFileInfo(path).suffix().toLower();
    for (int i = 0; i < 3; ++i)
        if (suffix == QLatin1String(kSuffixes[i]))
            m_format->setCurrentIndex(i);
}

void ExportDialog::formatChanged()
{
    const int index = m_format->currentIndex();
    QFileInfo info(m_path->text());
    m_path->setText(
        info.dir().filePath(info.completeBaseName() + '.' + QLatin1String(kSuffixes[index])));
    m_scale->setEnabled(index == 0);
}

void ExportDialog::updateOkButton()
{
    m_okButton->setEnabled(!m_path->text().trimmed().isEmpty());
}

QString ExportDialog::filePath() const
{
    QString path = m_path->text().trimmed();
    const QString wanted = QLatin1String(kSuffixes[m_format->currentIndex()]);
    if (QFileInfo(path).suffix().toLower() != wanted)
        path += '.' + wanted;
    return path;
}

ExportOptions ExportDialog::options() const
{
    ExportOptions options;
    options.width = m_width->value();
    options.height = m_height->value();
    options.scale = m_format->currentIndex() == 0 ? m_scale->value() : 1.0;
    options.lightTheme = m_light->isChecked();
    return options;
}

} // namespace ardrone::widgets
