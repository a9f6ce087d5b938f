#pragma once
/// \file What the report's parts write, whatever the document: the PDF (ReportDocument) and
/// the editable LaTeX source (LatexDocument) receive the same elements in the same order, so
/// both hold the same questions, numbers, tables, figures and discussion spaces.
#include "app/report/report_figures.h"
#include "app/report/report_table.h"

#include <string>
#include <vector>

namespace ardrone::report {

/// The plain title block at the top of the first page (the course's own cover page, when given,
/// goes before it).
struct TitleBlock {
    std::string course;
    std::string title;
    std::string authors; ///< may be empty
    std::string date;
    std::string generator;             ///< "AR.Drone Lab Workbench 0.1.0 (ardrone-lab report)"
    std::vector<std::string> settings; ///< "Data and settings" lines
};

/// Heading of the space left for the students' discussion, and of the workbench's own.
constexpr const char* kOwnDiscussionHeading = "Discussion (your own words)";
constexpr const char* kStaffDiscussionHeading = "Workbench's discussion (for teaching staff)";

/// The part a handout question belongs to: "2 Modeling" for 2.x, "3 Identification of the
/// closed-loop height dynamics" for 3.x, "" otherwise.
inline std::string partHeading(const std::string& number)
{
    if (number.rfind("2.", 0) == 0)
        return "2 Modeling";
    if (number.rfind("3.", 0) == 0)
        return "3 Identification of the closed-loop height dynamics";
    return {};
}

class ReportSink {
public:
    virtual ~ReportSink() = default;
    virtual void titleBlock(const TitleBlock& block) = 0;
    /// "2.11", "Root locus of scheme 1", the handout's question.
    virtual void section(const std::string& number, const std::string& title,
                         const std::string& quote) = 0;
    virtual void paragraph(const std::string& text) = 0;
    /// A sub-heading kept with what follows it.
    virtual void subheading(const std::string& text) = 0;
    virtual void bullets(const std::vector<std::string>& items) = 0;
    /// A highlighted "data missing" note.
    virtual void missing(const std::string& why) = 0;
    virtual void table(const ReportTable& table) = 0;
    virtual void figure(const RenderedFigure& figure) = 0;
    /// With `space`, the empty space headed kOwnDiscussionHeading; then `staff` (paragraphs, if
    /// any) under kStaffDiscussionHeading.
    virtual void discussion(const std::vector<std::string>& staff, bool space) = 0;
};

} // namespace ardrone::report
