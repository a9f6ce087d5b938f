#pragma once
#include "widgets/plot/plot_types.h"

#include <QDialog>
#include <QStringList>

#include <functional>

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace ardrone::widgets {

/// The one dialog of every export: where to save (a file name field across the dialog), the
/// format (PNG, PDF, SVG; CSV of the plotted data where offered), the figure's size and its
/// background (light for print, or the current theme). The folder and the background are
/// remembered between exports.
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// `baseName`: the file name suggested (without suffix), in the folder of the last export.
    ExportDialog(const QString& baseName, QSize currentSize, QWidget* parent = nullptr);

    /// Offers the plotted data as CSV too; `chosen`: CSV is the format selected.
    void offerCsv(bool chosen);

    QString filePath() const;
    /// True when CSV is chosen: the plotted data, not the figure, is written.
    bool csvChosen() const;
    ExportOptions options() const;
    /// The file name (without suffix) suggested for a figure: "Residual autocorrelation (99 %
    /// band)" -> "residual-autocorrelation-99-band", at most a few words long.
    static QString suggestedBaseName(const QString& figureTitle);
    /// A file name (without suffix) from what a figure shows: each part in lower case with
    /// letters, digits, '.' and '_' kept and any other run as one '-', empty parts dropped,
    /// joined by '-': {"Root locus", "kit", "pade3", "kp1"} -> "root-locus-kit-pade3-kp1".
    static QString fileNameFromParts(const QStringList& parts);
    /// What accept() asks when the file exists: true = replace it. By default a question box;
    /// tests answer it themselves.
    static void setReplaceQuestion(std::function<bool(QWidget*, const QString&)> question);

public slots:
    void accept() override;

private:
    static std::function<bool(QWidget*, const QString&)>& replaceQuestion();
    void browse();
    void formatChanged();
    /// A suffix typed into the path (.png, .pdf, .svg, .csv) selects that format.
    void pathEdited();
    /// Size, scale and background apply to pictures only; the tooltips say so.
    void updateControls();
    void updateOkButton();
    /// The format whose suffix `path` has, or -1.
    int formatOfPath(const QString& path) const;

    QLineEdit* m_path = nullptr;
    QComboBox* m_format = nullptr;
    QSpinBox* m_width = nullptr;
    QSpinBox* m_height = nullptr;
    QDoubleSpinBox* m_scale = nullptr;
    QComboBox* m_background = nullptr;
    QWidget* m_okButton = nullptr;
};

} // namespace ardrone::widgets
