#include "app/script/script_text.h"

#include "core/common/utf8.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <locale>
#include <sstream>
#include <vector>

namespace ardrone::script {

std::string literal(double value)
{
    if (std::isnan(value))
        return "NaN";
    if (std::isinf(value))
        return value > 0 ? "Inf" : "-Inf";
    // The shortest of 15..17 significant digits that reads back to the same double; the C
    // locale whatever the program's (a decimal comma is no MATLAB).
    std::string text;
    for (int digits = 15; digits <= 17; ++digits) {
        std::ostringstream out;
        out.imbue(std::locale::classic());
        out << std::setprecision(digits) << (value == 0.0 ? 0.0 : value); // -0 -> 0
        text = out.str();
        std::istringstream in(text);
        in.imbue(std::locale::classic());
        double back = 0.0;
        if (in >> back && back == value)
            break;
    }
    return text;
}

std::string rowLiteral(const std::vector<double>& values)
{
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i)
        text += (i ? ", " : "") + literal(values[i]);
    return text + "]";
}

std::string stepsLiteral(const std::vector<sim::HoverStep>& steps)
{
    std::vector<double> times, amplitudes;
    for (const sim::HoverStep& step : steps) {
        times.push_back(step.time);
        amplitudes.push_back(step.amplitude);
    }
    return rowLiteral(times) + ", " + rowLiteral(amplitudes);
}

std::string matrixLiteral(const Eigen::MatrixXd& matrix, bool multiline)
{
    std::string text = "[";
    for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
        if (r > 0)
            text += multiline ? ";\n    " : "; ";
        for (Eigen::Index c = 0; c < matrix.cols(); ++c)
            text += (c ? ", " : "") + literal(matrix(r, c));
    }
    return text + "]";
}

std::string rootsLiteral(const std::vector<std::complex<double>>& roots)
{
    std::string text = "[";
    for (std::size_t i = 0; i < roots.size(); ++i) {
        text += (i ? "; " : "") + literal(roots[i].real());
        if (roots[i].imag() != 0.0) {
            const std::string imaginary = literal(roots[i].imag());
            text += (imaginary.front() == '-' ? "" : "+") + imaginary + "i";
        }
    }
    return text + "]";
}

namespace {

/// The bytes of `text` from `at` that may stand as they are in a literal or a comment: a whole
/// UTF-8 sequence that is not a control character (0 when the byte at `at` may not).
std::size_t plainLength(const std::string& text, std::size_t at)
{
    const auto byte = static_cast<unsigned char>(text[at]);
    if (byte < 0x20 || byte == 0x7f)
        return 0;
    return utf8SequenceLength(text, at);
}

} // namespace

std::string quoted(const std::string& text)
{
    std::vector<std::string> parts; // 'runs' and char(N)
    std::string run;
    bool plain = true;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t length = plainLength(text, at);
        if (length == 0) {
            if (!run.empty())
                parts.push_back("'" + run + "'");
            run.clear();
            parts.push_back("char(" + std::to_string(static_cast<unsigned char>(text[at])) + ")");
            plain = false;
            ++at;
            continue;
        }
        for (std::size_t i = at; i < at + length; ++i)
            run += text[i] == '\'' ? std::string("''") : std::string(1, text[i]);
        at += length;
    }
    if (plain)
        return "'" + run + "'";
    if (!run.empty())
        parts.push_back("'" + run + "'");
    std::string out = "[";
    for (std::size_t i = 0; i < parts.size(); ++i)
        out += (i ? ", " : "") + parts[i];
    return out + "]";
}

std::string commentText(const std::string& text)
{
    std::string out;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t length = plainLength(text, at);
        if (length > 0) {
            out.append(text, at, length);
            at += length;
            continue;
        }
        const auto byte = static_cast<unsigned char>(text[at++]);
        if (byte == '\n' || byte == '\r' || byte == '\t') {
            out += byte == '\n' ? "\\n" : byte == '\r' ? "\\r" : "\\t";
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", unsigned(byte));
            out += hex;
        }
    }
    return out;
}

void ScriptText::section(const std::string& number, const std::string& title)
{
    m_text += "\n%% " + commentText(number + " " + title) + "\n";
}

void ScriptText::comment(const std::string& text)
{
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        m_text += line.empty() ? "%\n" : "% " + commentText(line) + "\n";
}

void ScriptText::code(const std::string& line)
{
    m_text += line + "\n";
}

void ScriptText::blank()
{
    m_text += "\n";
}

void ScriptText::check(const std::string& label, const std::string& expression,
                       const std::string& workbenchName, const std::string& workbenchLiteral,
                       CheckKind kind, double tolerance)
{
    const char* kindName = kind == CheckKind::Relative   ? "relative"
                           : kind == CheckKind::Absolute ? "absolute"
                                                         : "roots";
    char toleranceText[16];
    std::snprintf(toleranceText, sizeof toleranceText, "%.0e", tolerance);
    code(workbenchName + " = " + workbenchLiteral + "; % the workbench's value");
    code("checks = ardrone_lab_check(checks, " + quoted(label) + ", " + expression + ", " +
         workbenchName + ", '" + kindName + "', " + toleranceText + ");");
    ++m_checks;
}

} // namespace ardrone::script
