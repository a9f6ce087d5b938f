#include "app/report/report_text.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/lti/polynomial.h"

#include <QFile>

#include <algorithm>
#include <mutex>
#include <sstream>

// The prose is compiled into the static library ardrone_app: its resources need an explicit
// registration (outside any namespace) before the first use, also without the main window.
static void registerReportResources()
{
    Q_INIT_RESOURCE(resources);
}

namespace ardrone::report {

std::string num(double value, int digits)
{
    return formatNumber(value, digits);
}

std::string complexText(std::complex<double> c, int digits)
{
    const double scale = std::max(1.0, std::abs(c));
    if (std::abs(c.imag()) <= 1e-9 * scale)
        return num(c.real(), digits);
    return num(c.real(), digits) + (c.imag() < 0 ? " - " : " + ") +
           num(std::abs(c.imag()), digits) + "j";
}

std::string rootsText(std::vector<std::complex<double>> roots, int digits)
{
    std::sort(roots.begin(), roots.end(), [](auto a, auto b) {
        return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
    });
    std::string text;
    for (const auto& r : roots) {
        const double scale = std::max(1.0, std::abs(r));
        if (r.imag() < -1e-9 * scale)
            continue;
        if (!text.empty())
            text += ", ";
        if (r.imag() > 1e-9 * scale)
            text += num(r.real(), digits) + " ± " + num(r.imag(), digits) + "j";
        else
            text += num(r.real(), digits);
    }
    return text.empty() ? "none" : text;
}

std::string tfText(const lti::TransferFunction& tf, int digits)
{
    std::string text =
        "(" + tf.num.toString("s", digits) + ") / (" + tf.den.toString("s", digits) + ")";
    if (tf.delay > 0.0)
        text += " e^(-" + num(tf.delay, digits) + " s)";
    return text;
}

std::string polyText(const std::vector<double>& coefficients)
{
    return lti::Polynomial(coefficients).toString("s", 5);
}

std::string asSentence(std::string text)
{
    if (!text.empty() && text.front() >= 'a' && text.front() <= 'z')
        text.front() = char(text.front() - 'a' + 'A');
    if (!text.empty() && text.back() != '.')
        text += '.';
    return text;
}

std::string fileStem(double kp)
{
    std::string text = num(kp, 3);
    std::replace(text.begin(), text.end(), '.', '_');
    if (text.find('_') == std::string::npos)
        text += "_0";
    return text;
}

Prose::Prose(const char* resource) : m_resource(resource)
{
    static std::once_flag registered;
    std::call_once(registered, registerReportResources);
    QFile file(QString::fromUtf8(resource));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        throw ComputationError(m_resource + ": the report's prose is missing from the program");
    std::istringstream in(file.readAll().toStdString());
    std::vector<std::string>* current = nullptr;
    bool open = false; // the last element takes more lines
    for (std::string line; std::getline(in, line);) {
        // Continuation lines may be indented (list items).
        const std::size_t indent = std::min(line.find_first_not_of(' '), line.size());
        if (line.rfind("## ", 0) == 0) {
            current = &m_entries[line.substr(3)];
            open = false;
        } else if (!current) {
            continue;
        } else if (indent == line.size()) {
            open = false;
        } else if (line.rfind("- ", 0) == 0) {
            current->push_back(line.substr(2));
            open = true;
        } else if (open) {
            current->back() += " " + line.substr(indent);
        } else {
            current->push_back(line);
            open = true;
        }
    }
}

const std::vector<std::string>& Prose::entry(const std::string& key) const
{
    const auto found = m_entries.find(key);
    if (found == m_entries.end() || found->second.empty())
        throw ComputationError(m_resource + ": no entry \"" + key + "\"");
    return found->second;
}

namespace {

std::string filled(std::string text, const ProseFields& fields, const std::string& where)
{
    for (const auto& [name, value] : fields) {
        const std::string field = "${" + name + "}";
        for (std::size_t at = text.find(field); at != std::string::npos;
             at = text.find(field, at + value.size()))
            text.replace(at, field.size(), value);
    }
    if (text.find("${") != std::string::npos)
        throw ComputationError(where + ": a field has no value in \"" + text + "\"");
    return text;
}

} // namespace

std::string Prose::text(const std::string& key, const ProseFields& fields) const
{
    const std::vector<std::string>& paragraphs = entry(key);
    if (paragraphs.size() != 1)
        throw ComputationError(m_resource + ": entry \"" + key + "\" is not one paragraph");
    return filled(paragraphs.front(), fields, m_resource + " " + key);
}

std::vector<std::string> Prose::items(const std::string& key, const ProseFields& fields) const
{
    std::vector<std::string> out;
    for (const std::string& item : entry(key))
        out.push_back(filled(item, fields, m_resource + " " + key));
    return out;
}

} // namespace ardrone::report
