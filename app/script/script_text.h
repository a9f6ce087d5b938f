#pragma once
/// \file MATLAB/Octave source text: number literals that read back bit for bit (the shortest of
/// 15..17 significant digits), matrices, root lists, quoted strings, and the script's sections and
/// checks.
#include "core/sim/hover_simulation.h"

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

namespace ardrone::script {

/// The shortest %.15g..%.17g that reads back exactly ("0.42", "0.12727922061357855"); NaN and
/// Inf as MATLAB spells them.
std::string literal(double value);
/// [a, b, c] (a row).
std::string rowLiteral(const std::vector<double>& values);
/// "[t1, t2], [a1, a2]": the times [s] and amplitudes [m] of reference steps, as the script's
/// functions take them.
std::string stepsLiteral(const std::vector<sim::HoverStep>& steps);
/// [a, b; c, d], one matrix row per line after the first when `multiline`.
std::string matrixLiteral(const Eigen::MatrixXd& matrix, bool multiline = false);
/// [r1; r2; ...] with complex entries written re+imi (no spaces, so a row stays one element).
std::string rootsLiteral(const std::vector<std::complex<double>>& roots);
/// The one rule for text in a string literal: 'text' with ' doubled; a character that may not
/// stand between quotes (a line break or another control character, a byte that is not UTF-8)
/// becomes char(N) in a concatenation, ['a', char(10), 'b'], so no name can end the literal.
std::string quoted(const std::string& text);
/// The one rule for text in a comment: line breaks, other control characters and bytes that are
/// not UTF-8 are written \n, \r, \t, \xHH, so a comment line stays one comment line whatever
/// a name holds (section() and comment() apply it to every line).
std::string commentText(const std::string& text);

/// How a check compares (see ardrone_lab_check.m).
enum class CheckKind { Relative, Absolute, Roots };

/// The script being written: sections, comments, code and checks.
class ScriptText {
public:
    /// "%% 2.7 title" after a blank line (a MATLAB cell, an Octave comment); the title through
    /// commentText.
    void section(const std::string& number, const std::string& title);
    /// One "% " line per line of `text` (split at '\n'), each through commentText.
    void comment(const std::string& text);
    void code(const std::string& line);
    void blank();
    /// `name_workbench = <workbench>;` then the call of ardrone_lab_check that prints the
    /// script's `expression` beside it: one checked quantity.
    void check(const std::string& label, const std::string& expression,
               const std::string& workbenchName, const std::string& workbenchLiteral,
               CheckKind kind, double tolerance);

    int checks() const { return m_checks; }
    const std::string& text() const { return m_text; }

private:
    std::string m_text;
    int m_checks = 0;
};

} // namespace ardrone::script
