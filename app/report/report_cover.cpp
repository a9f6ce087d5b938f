#include "app/report/report_cover.h"

#include "core/common/error.h"

// qpdf's headers warn unless told which of its smart pointers a program uses: none of the old ones.
#define POINTERHOLDER_TRANSITION 4
#include <qpdf/QPDF.hh>
#include <qpdf/QPDFPageDocumentHelper.hh>
#include <qpdf/QPDFWriter.hh>

#include <filesystem>
#include <system_error>

namespace ardrone::report {

namespace {

std::string coverLabel(const std::string& path)
{
    return "--cover '" + path + "'";
}

/// The PDF at `path`, parsed (its pages are read when used).
void open(QPDF& pdf, const std::string& path, const std::string& label)
{
    pdf.setSuppressWarnings(true);
    try {
        pdf.processFile(path.c_str());
    } catch (const std::exception& error) {
        throw InputError(label + ": not a readable PDF (" + error.what() + ")");
    }
}

} // namespace

void checkCover(const std::string& path)
{
    namespace fs = std::filesystem;
    const std::string label = coverLabel(path);
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status))
        throw InputError(label + ": no such file");
    if (!fs::is_regular_file(status))
        throw InputError(label + ": not a regular file");
    const auto size = fs::file_size(path, ec);
    if (ec)
        throw InputError(label + ": cannot be read (" + ec.message() + ")");
    if (size > std::uintmax_t(kMaxCoverBytes))
        throw InputError(label + ": larger than " + std::to_string(kMaxCoverBytes >> 20) +
                         " MB, not a cover page");
    QPDF pdf;
    open(pdf, path, label);
    try {
        if (QPDFPageDocumentHelper(pdf).getAllPages().empty())
            throw InputError(label + ": the PDF has no page");
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& error) {
        throw InputError(label + ": not a readable PDF (" + error.what() + ")");
    }
}

void prependCover(const std::string& cover, const std::string& body, const std::string& to)
{
    QPDF coverPdf, bodyPdf;
    open(coverPdf, cover, coverLabel(cover));
    open(bodyPdf, body, "the report's PDF '" + body + "'");
    try {
        const std::vector<QPDFPageObjectHelper> pages =
            QPDFPageDocumentHelper(coverPdf).getAllPages();
        if (pages.empty())
            throw InputError(coverLabel(cover) + ": the PDF has no page");
        // A page of another file is copied with everything it uses (fonts, images).
        QPDFPageDocumentHelper(bodyPdf).addPage(pages.front(), true);
        QPDFWriter writer(bodyPdf, to.c_str());
        writer.write();
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& error) {
        throw InputError("cannot write '" + to + "' with the cover " + coverLabel(cover) + ": " +
                         error.what());
    }
}

} // namespace ardrone::report
