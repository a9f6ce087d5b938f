#include "app/gui/start_here.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QToolButton>

namespace ardrone::app {

namespace {
constexpr const char* kHiddenKey = "startHere/hidden";
constexpr const char* kPanelScheme = "panel:";

QString panelLink(const QString& section, const QString& title)
{
    return QStringLiteral("<a href=\"%1%2\">%3 %2</a>")
        .arg(QLatin1String(kPanelScheme), title, section);
}
} // namespace

StartHereBar::StartHereBar(QWidget* parent) : QFrame(parent)
{
    setObjectName(QStringLiteral("startHereBar"));
    setFrameShape(QFrame::StyledPanel);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 2, 4, 2);
    auto* label = new QLabel(this);
    m_text = label;
    label->setObjectName(QStringLiteral("startHereText"));
    label->setTextFormat(Qt::RichText);
    label->setWordWrap(true);
    label->setToolTip(tr("The handout's questions in order; each link opens its panel"));
    connect(label, &QLabel::linkActivated, this, &StartHereBar::linkActivated);
    layout->addWidget(label, 1);
    auto* hideButton = new QToolButton(this);
    hideButton->setObjectName(QStringLiteral("startHereHide"));
    hideButton->setText(tr("Hide"));
    hideButton->setToolTip(tr("Hide this line (View > Start here shows it again)"));
    connect(hideButton, &QToolButton::clicked, this, [this] {
        setHiddenByUser(true);
        hide();
        emit dismissed();
    });
    layout->addWidget(hideButton, 0, Qt::AlignTop);
    refreshText();
}

void StartHereBar::changeEvent(QEvent* event)
{
    QFrame::changeEvent(event);
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::StyleChange)
        refreshText();
}

/// The links in the palette's link colour (a rich-text label keeps the colour it was made with).
void StartHereBar::refreshText()
{
    const QString link = palette().color(QPalette::Link).name();
    const QString arrow = QStringLiteral(" &rarr; ");
    QString text = tr("<b>Start here:</b> ") + panelLink(QStringLiteral("2.1-2.9"), tr("Model")) +
                   arrow + panelLink(QStringLiteral("2.10"), tr("Height control")) + arrow +
                   panelLink(QStringLiteral("2.11"), tr("Root locus")) + arrow +
                   panelLink(QStringLiteral("3.1-3.2"), tr("Experiments")) +
                   tr(" (<a href=\"flights:course\">course flights</a>)") + arrow +
                   panelLink(QStringLiteral("3.3"), tr("Identification")) + arrow +
                   tr("<a href=\"report:write\">lab report</a>");
    text.replace(QStringLiteral("<a href"), QStringLiteral("<a style=\"color:%1\" href").arg(link));
    m_text->setText(text);
}

bool StartHereBar::hiddenByUser()
{
    return QSettings().value(QLatin1String(kHiddenKey), false).toBool();
}

void StartHereBar::setHiddenByUser(bool hidden)
{
    QSettings().setValue(QLatin1String(kHiddenKey), hidden);
}

void StartHereBar::linkActivated(const QString& link)
{
    if (link.startsWith(QLatin1String(kPanelScheme)))
        emit panelRequested(link.mid(int(qstrlen(kPanelScheme))));
    else if (link == QLatin1String("flights:course"))
        emit courseFlightsRequested();
    else if (link == QLatin1String("report:write"))
        emit reportRequested();
}

} // namespace ardrone::app
