#pragma once
/// \file The one CSV writer of the program (flight export, recordings, report tables, plot data,
/// the CLI). One quoting rule, RFC 4180: a field holding a comma, a quote, CR or LF is put in
/// quotes and its quotes are doubled. One number format: the shortest text that reads back to
/// the same double (std::to_chars), so "0.5" stays "0.5" and nothing is lost. Rows end in "\n".
/// Not finite numbers are written "nan", "inf" and "-inf" (what std::from_chars, MATLAB's
/// readmatrix and pandas read back); the flight readers refuse them.
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace ardrone::io {

/// `text` as one CSV field: unchanged, or quoted with its quotes doubled.
std::string csvField(std::string_view text);
/// The shortest text that reads back to exactly `value` ("0.1", "-0", "5e-324", "nan", "inf").
std::string csvNumber(double value);

/// Builds CSV text row by row: fields are separated by commas, endRow() ends the row with "\n".
/// take() or writeTo() hand over the text built so far (to stream a long file out in pieces);
/// the row goes on where it was.
class CsvWriter {
public:
    CsvWriter& text(std::string_view field);
    CsvWriter& number(double value);
    /// An empty cell (a series shorter than its neighbours).
    CsvWriter& blank();
    void endRow();
    /// One row of text fields.
    void row(const std::vector<std::string>& fields);

    const std::string& str() const { return m_text; }
    /// The text built so far; the writer's text is then empty.
    std::string take();
    /// Writes the text built so far to `out`; the writer's text is then empty.
    void writeTo(std::ostream& out);

private:
    void separate();

    std::string m_text;
    bool m_rowStarted = false;
};

} // namespace ardrone::io
