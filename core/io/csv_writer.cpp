#include "core/io/csv_writer.h"

#include <charconv>
#include <cmath>
#include <ostream>
#include <utility>

namespace ardrone::io {

namespace {

void appendNumber(std::string& text, double value)
{
    // A NaN's sign carries no meaning; std::to_chars would write "-nan" for some.
    if (std::isnan(value)) {
        text += "nan";
        return;
    }
    char buffer[32]; // the longest shortest form, "-2.2250738585072014e-308", has 24
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    text.append(buffer, result.ptr);
}

} // namespace

std::string csvField(std::string_view text)
{
    if (text.find_first_of(",\"\r\n") == std::string_view::npos)
        return std::string(text);
    std::string quoted;
    quoted.reserve(text.size() + 2);
    quoted += '"';
    for (const char c : text) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

std::string csvNumber(double value)
{
    std::string text;
    appendNumber(text, value);
    return text;
}

void CsvWriter::separate()
{
    if (m_rowStarted)
        m_text += ',';
    m_rowStarted = true;
}

CsvWriter& CsvWriter::text(std::string_view field)
{
    separate();
    m_text += csvField(field);
    return *this;
}

CsvWriter& CsvWriter::number(double value)
{
    separate();
    appendNumber(m_text, value);
    return *this;
}

CsvWriter& CsvWriter::blank()
{
    separate();
    return *this;
}

void CsvWriter::endRow()
{
    m_text += '\n';
    m_rowStarted = false;
}

void CsvWriter::row(const std::vector<std::string>& fields)
{
    for (const std::string& field : fields)
        text(field);
    endRow();
}

std::string CsvWriter::take()
{
    std::string built = std::move(m_text);
    m_text.clear();
    return built;
}

void CsvWriter::writeTo(std::ostream& out)
{
    out << m_text;
    m_text.clear();
}

} // namespace ardrone::io
