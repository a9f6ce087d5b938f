#pragma once
/// \file Numbers, roots and transfer functions as the report prints them, and the report's
/// prose: the fixed paragraphs live in resources/report/*.md (compiled into the program by
/// resources.qrc) and are filled in here.
///
/// Prose file format: "## key" starts an entry; its lines join with one space (leading spaces
/// dropped); a line starting "- " starts a list item; a blank line ends a paragraph; "${name}"
/// is replaced by the value the code gives for `name`; lines before the first entry (a comment
/// for the reader) are skipped.
#include "core/lti/transfer_function.h"

#include <complex>
#include <map>
#include <string>
#include <vector>

namespace ardrone::report {

std::string num(double value, int digits = 4);
/// "a + bj", or "a" when the imaginary part is negligible.
std::string complexText(std::complex<double> c, int digits = 4);
/// Roots as text, a conjugate pair once as "a ± bj"; "none" when empty.
std::string rootsText(std::vector<std::complex<double>> roots, int digits = 4);
/// "(num) / (den)" with " e^(-tau s)" for a delay, coefficients to `digits` significant digits.
std::string tfText(const lti::TransferFunction& tf, int digits = 5);
std::string polyText(const std::vector<double>& coefficients);
/// A note ("both loops have DC gain 1") as a sentence: capital first letter, final full stop.
std::string asSentence(std::string text);
/// A gain as a file-name part: 2.4 -> "2_4", 1 -> "1_0".
std::string fileStem(double kp);

/// Values for the ${name} fields of a prose entry.
using ProseFields = std::map<std::string, std::string>;

/// The entries of one prose file.
class Prose {
public:
    /// Reads `resource` (":/report/model.md"); throws ComputationError if it is missing.
    explicit Prose(const char* resource);
    /// The entry `key` as one paragraph with its fields filled in. Throws ComputationError
    /// for an unknown key or a field without a value.
    std::string text(const std::string& key, const ProseFields& fields = {}) const;
    /// The list items of the entry `key`, fields filled in.
    std::vector<std::string> items(const std::string& key, const ProseFields& fields = {}) const;

private:
    const std::vector<std::string>& entry(const std::string& key) const;
    std::string m_resource;
    std::map<std::string, std::vector<std::string>> m_entries; ///< key -> paragraph or items
};

} // namespace ardrone::report
