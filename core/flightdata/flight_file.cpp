#include "core/flightdata/flight_file.h"

#include "core/common/decimal.h"
#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flightdata/mat_file.h"
#include "core/io/output_file.h"

#include <matio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

namespace ardrone::io {

using detail::declaredBytes;
using detail::dimsOf;
using detail::elementCount;
using detail::fileLabel;
using detail::MatHandle;
using detail::VarHandle;

namespace {

constexpr double kUniformRelTol = 1e-6; ///< relative spread of intervals still "uniform"
constexpr int kMaxStructDepth = 16;     ///< nesting shown by listMatVariables
constexpr std::size_t kMaxFieldsListed = 1000;

std::string classNameOf(const matvar_t* var)
{
    if (var->isLogical)
        return "logical";
    switch (var->class_type) {
    case MAT_C_EMPTY:
        return "empty";
    case MAT_C_CELL:
        return "cell";
    case MAT_C_STRUCT:
        return "struct";
    case MAT_C_OBJECT:
        return "object";
    case MAT_C_CHAR:
        return "char";
    case MAT_C_SPARSE:
        return "sparse";
    case MAT_C_DOUBLE:
        return "double";
    case MAT_C_SINGLE:
        return "single";
    case MAT_C_INT8:
        return "int8";
    case MAT_C_UINT8:
        return "uint8";
    case MAT_C_INT16:
        return "int16";
    case MAT_C_UINT16:
        return "uint16";
    case MAT_C_INT32:
        return "int32";
    case MAT_C_UINT32:
        return "uint32";
    case MAT_C_INT64:
        return "int64";
    case MAT_C_UINT64:
        return "uint64";
    case MAT_C_FUNCTION:
        return "function";
    case MAT_C_OPAQUE:
        return "opaque";
    }
    return "unknown";
}

std::string describe(const matvar_t* var)
{
    return classNameOf(var) + " " + dimensionsText(dimsOf(var));
}

/// Field `index` of the first element of a struct, with matio's storage checked: a damaged
/// file can leave the field table short or empty, and matio's accessors would read through it.
matvar_t* structFieldAt(matvar_t* var, unsigned index)
{
    if (!var || var->class_type != MAT_C_STRUCT || !var->data || elementCount(var) < 1)
        return nullptr;
    if (index >= Mat_VarGetNumberOfFields(var) || var->nbytes / sizeof(matvar_t*) <= index)
        return nullptr;
    return static_cast<matvar_t* const*>(var->data)[index];
}

matvar_t* field(matvar_t* structVar, const char* name)
{
    if (!structVar || structVar->class_type != MAT_C_STRUCT)
        return nullptr;
    char* const* names = Mat_VarGetStructFieldnames(structVar);
    const unsigned count = Mat_VarGetNumberOfFields(structVar);
    for (unsigned i = 0; names && i < count; ++i)
        if (names[i] && std::strcmp(names[i], name) == 0)
            return structFieldAt(structVar, i);
    return nullptr;
}

MatVariableInfo infoOf(matvar_t* var, const std::string& path, int depth)
{
    MatVariableInfo info;
    info.name = path;
    info.className = classNameOf(var);
    info.dimensions = dimsOf(var);
    info.isComplex = var->isComplex != 0;
    if (var->class_type == MAT_C_STRUCT && elementCount(var) == 1 && depth < kMaxStructDepth) {
        const unsigned fieldCount = Mat_VarGetNumberOfFields(var);
        char* const* names = Mat_VarGetStructFieldnames(var);
        for (unsigned i = 0; names && i < fieldCount && i < kMaxFieldsListed; ++i) {
            matvar_t* child = structFieldAt(var, i);
            const std::string fieldName = names[i] ? names[i] : "?";
            if (child)
                info.fields.push_back(infoOf(child, path + "." + fieldName, depth + 1));
        }
    }
    return info;
}

/// A real numeric matrix as doubles (column-major storage of matio -> Eigen).
Eigen::MatrixXd toMatrix(const matvar_t* var, const std::string& where)
{
    const std::string kind = describe(var);
    if (var->class_type == MAT_C_STRUCT || var->class_type == MAT_C_CELL ||
        var->class_type == MAT_C_CHAR || var->class_type == MAT_C_SPARSE ||
        var->class_type == MAT_C_EMPTY || var->class_type == MAT_C_OBJECT ||
        var->class_type == MAT_C_FUNCTION || var->class_type == MAT_C_OPAQUE)
        throw InputError(where + " is a " + kind + ", not a numeric array");
    if (var->isComplex)
        throw InputError(where + " is complex (" + kind + "); a real array is needed");
    const std::vector<std::size_t> dims = dimsOf(var);
    if (dims.size() < 2)
        throw InputError(where + " has no dimensions (damaged variable)");
    for (std::size_t k = 2; k < dims.size(); ++k)
        if (dims[k] != 1)
            throw InputError(where + " is " + dimensionsText(dims) +
                             ": a 2-D array (N x k) is needed");
    const std::size_t rows = dims[0], cols = dims[1];
    const std::size_t count = elementCount(var);
    if (count == 0)
        return Eigen::MatrixXd(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    const std::size_t elementBytes = Mat_SizeOfClass(var->class_type);
    if (count == std::numeric_limits<std::size_t>::max() || elementBytes == 0 ||
        count > kMaxVariableBytes / sizeof(double))
        throw InputError(where + " is " + dimensionsText(dims) + ", larger than the " +
                         detail::byteSizeText(kMaxVariableBytes) + " limit");
    if (!var->data || var->nbytes < count * elementBytes)
        throw InputError(where + " (" + kind + ") holds less data than its size says (damaged)");
    Eigen::MatrixXd matrix(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    double* out = matrix.data();
    const void* data = var->data;
    auto copy = [&](auto tag) {
        using T = decltype(tag);
        const T* in = static_cast<const T*>(data);
        for (std::size_t i = 0; i < count; ++i)
            out[i] = static_cast<double>(in[i]);
    };
    switch (var->class_type) {
    case MAT_C_DOUBLE:
        copy(double{});
        break;
    case MAT_C_SINGLE:
        copy(float{});
        break;
    case MAT_C_INT8:
        copy(std::int8_t{});
        break;
    case MAT_C_UINT8:
        copy(std::uint8_t{});
        break;
    case MAT_C_INT16:
        copy(std::int16_t{});
        break;
    case MAT_C_UINT16:
        copy(std::uint16_t{});
        break;
    case MAT_C_INT32:
        copy(std::int32_t{});
        break;
    case MAT_C_UINT32:
        copy(std::uint32_t{});
        break;
    case MAT_C_INT64:
        copy(std::int64_t{});
        break;
    case MAT_C_UINT64:
        copy(std::uint64_t{});
        break;
    default:
        throw InputError(where + " is a " + kind + ", not a numeric array");
    }
    return matrix;
}

/// A vector (N x 1 or 1 x N) or one 1-based column of an N x k matrix.
std::vector<double> toVector(const matvar_t* var, int column, const std::string& where)
{
    const Eigen::MatrixXd m = toMatrix(var, where);
    if (column > 0) {
        if (column > m.cols())
            throw InputError(where + " is " + dimensionsText(dimsOf(var)) + ": it has no column " +
                             std::to_string(column));
        const Eigen::VectorXd c = m.col(column - 1);
        return std::vector<double>(c.data(), c.data() + c.size());
    }
    if (m.rows() != 1 && m.cols() != 1 && m.size() != 0)
        throw InputError(where + " is " + dimensionsText(dimsOf(var)) +
                         ": a vector is needed (or give a column, e.g. '" +
                         where.substr(where.rfind(' ') + 1) + ":1')");
    return std::vector<double>(m.data(), m.data() + m.size());
}

/// Removes a temporary file when it goes out of scope.
struct TempFile {
    std::string path;
    TempFile() = default;
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    ~TempFile()
    {
        if (!path.empty()) {
            std::error_code ec;
            std::filesystem::remove(path, ec);
        }
    }
};

struct OpenedFile {
    /// Taken once the helper made the copy (the helper needs no lock; matio in here does).
    std::optional<detail::MatioLock> lock;
    TempFile converted; ///< files are read through a checked v5 copy (see copyToMat5InHelper)
    MatHandle mat;
    std::vector<VarHandle> infos; ///< every top-level variable, info only
};

void openAndList(const std::string& path, OpenedFile& file)
{
    const detail::MatKind kind = detail::checkMatFile(path);
    file.converted.path = detail::copyToMat5InHelper(path, kind);
    file.lock.emplace();
    try {
        file.mat = detail::openMatForReading(file.converted.path);
    } catch (const InputError&) { // the copy is the helper's work: name the flight and it
        throw InputError(fileLabel(path) + " cannot be read: the MAT reader helper '" +
                         detail::matCopyHelperPath() +
                         "' finished without a readable copy of it (is it ardrone-mat-copy? see "
                         "ARDRONE_MAT_COPY)");
    }
    Mat_Rewind(file.mat.get());
    while (file.infos.size() <= detail::kMaxVariables) {
        matvar_t* var = Mat_VarReadNextInfo(file.mat.get());
        if (!var)
            break;
        file.infos.emplace_back(var);
    }
    if (file.infos.size() > detail::kMaxVariables)
        throw InputError(fileLabel(path) + " holds more than " +
                         std::to_string(detail::kMaxVariables) + " variables (damaged?)");
    const std::string why = detail::matioLog();
    if (file.infos.empty() && !why.empty())
        throw InputError(fileLabel(path) +
                         (kind == detail::MatKind::Mat73 ? " is a MAT v7.3 (HDF5) file that" : "") +
                         " cannot be read, it is truncated or damaged (matio: " + why + ")");
}

std::string inventory(const OpenedFile& file)
{
    if (file.infos.empty())
        return "no variables";
    std::string text;
    std::size_t listed = 0;
    for (const auto& var : file.infos) {
        if (listed == 8) {
            text += ", ...";
            break;
        }
        if (!text.empty())
            text += ", ";
        text += std::string(var->name ? var->name : "?") + " (" + describe(var.get()) + ")";
        ++listed;
    }
    return text;
}

/// Reads one top-level variable completely, after checking its declared size.
VarHandle readVariable(const std::string& path, OpenedFile& file, const matvar_t* info)
{
    const std::string name = info->name ? info->name : "";
    const std::uintmax_t bytes = declaredBytes(const_cast<matvar_t*>(info), 0);
    if (bytes > kMaxVariableBytes)
        throw InputError(fileLabel(path) + ": variable '" + name + "' declares " +
                         detail::byteSizeText(bytes) + " of data, above the " +
                         detail::byteSizeText(kMaxVariableBytes) + " limit (not read)");
    detail::clearMatioLog();
    VarHandle var(Mat_VarRead(file.mat.get(), name.c_str()));
    if (!var) {
        const std::string why = detail::matioLog();
        throw InputError(fileLabel(path) + ": variable '" + name +
                         "' cannot be read; the file is truncated or damaged" +
                         (why.empty() ? std::string() : " (matio: " + why + ")"));
    }
    if (var->class_type != MAT_C_STRUCT && var->class_type != MAT_C_CELL &&
        elementCount(var.get()) > 0 && !var->data) {
        const std::string why = detail::matioLog();
        throw InputError(fileLabel(path) + ": the data of variable '" + name +
                         "' cannot be read; the file is truncated or damaged" +
                         (why.empty() ? std::string() : " (matio: " + why + ")"));
    }
    return var;
}

bool hasField(const matvar_t* structVar, const char* name)
{
    return field(const_cast<matvar_t*>(structVar), name) != nullptr;
}

/// A "Structure With Time": struct with time and signals.values.
bool isStructureWithTime(const matvar_t* info)
{
    if (info->class_type != MAT_C_STRUCT || elementCount(info) != 1)
        return false;
    matvar_t* signals = field(const_cast<matvar_t*>(info), "signals");
    return hasField(info, "time") && signals && hasField(signals, "values");
}

std::string sampleIntervalText(double dt)
{
    return formatNumber(dt, 6) + " s";
}

void addSamplingWarnings(FlightRecord& record)
{
    if (record.time.size() < 2 || isUniformlySampled(record))
        return;
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (std::size_t i = 1; i < record.time.size(); ++i) {
        lo = std::min(lo, record.time[i] - record.time[i - 1]);
        hi = std::max(hi, record.time[i] - record.time[i - 1]);
    }
    record.warnings.push_back("the sample interval is not uniform: it varies from " +
                              sampleIntervalText(lo) + " to " + sampleIntervalText(hi));
}

/// A written MAT v5 `temp` must hold every byte its variables declare (matio does not check
/// its writes of v5 data).
void checkWrittenMat5(const std::string& temp, const std::string& path)
{
    try {
        detail::checkMatFile(temp);
    } catch (const InputError&) {
        throw InputError("cannot write " + fileLabel(path) + ": " + writeFailureReason(temp) +
                         " (the file came out cut short)");
    }
}

matvar_t* createDouble(const char* name, std::size_t rows, std::size_t cols, const double* data)
{
    std::size_t dims[2] = {rows, cols};
    return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(data), 0);
}

matvar_t* createChar(const char* name, const std::string& text)
{
    std::size_t dims[2] = {text.empty() ? 0u : 1u, text.size()};
    return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims,
                         text.empty() ? nullptr : const_cast<char*>(text.data()), 0);
}

} // namespace

const std::vector<std::string>& labSignalNames()
{
    static const std::vector<std::string> names = {"phi", "theta", "psi", "u", "v",
                                                   "w",   "x_e",   "y_e", "h"};
    return names;
}

const std::vector<std::string>& labSignalUnits()
{
    static const std::vector<std::string> units = {"rad", "rad", "rad", "m/s", "m/s",
                                                   "m/s", "m",   "m",   "m"};
    return units;
}

std::string dimensionsText(const std::vector<std::size_t>& dimensions)
{
    if (dimensions.empty())
        return "0x0";
    std::string text;
    for (std::size_t i = 0; i < dimensions.size(); ++i)
        text += (i ? "x" : "") + std::to_string(dimensions[i]);
    return text;
}

SignalRef parseSignalRef(const std::string& text)
{
    SignalRef ref;
    const auto colon = text.rfind(':');
    if (colon == std::string::npos) {
        ref.path = text;
        return ref;
    }
    ref.path = text.substr(0, colon);
    const std::optional<long long> value = parseWholeDecimal(text.substr(colon + 1));
    if (!value || *value < 1 || *value > 1000000)
        throw InputError("signal '" + text + "': the column after ':' must be a whole number >= 1");
    ref.column = static_cast<int>(*value);
    if (ref.path.empty())
        throw InputError("signal '" + text + "': no variable name before ':'");
    return ref;
}

std::string matFormatName(const std::string& path)
{
    return detail::matKindName(detail::checkMatFile(path));
}

std::vector<MatVariableInfo> listMatVariables(const std::string& path)
{
    OpenedFile file;
    openAndList(path, file);
    std::vector<MatVariableInfo> infos;
    for (const auto& var : file.infos)
        infos.push_back(infoOf(var.get(), var->name ? var->name : "?", 0));
    if (infos.empty()) {
        const std::string why = detail::matioLog();
        if (!why.empty())
            throw InputError(fileLabel(path) +
                             " is damaged: no variable can be read (matio: " + why + ")");
    }
    return infos;
}

void validateFlightRecord(const FlightRecord& record, const std::string& what)
{
    const std::size_t n = record.time.size();
    if (n == 0)
        throw InputError(what + ": the time array is empty");
    if (n < 2)
        throw InputError(what + ": only 1 sample; at least 2 are needed");
    if (record.height.size() != n)
        throw InputError(what + ": " + std::to_string(record.height.size()) +
                         " height samples for " + std::to_string(n) + " time samples");
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(record.time[i]))
            throw InputError(what + ": time sample " + std::to_string(i + 1) + " is " +
                             formatNumber(record.time[i]));
        if (i > 0 && !(record.time[i] > record.time[i - 1]))
            throw InputError(what + ": time is not increasing at sample " + std::to_string(i + 1) +
                             " (" + formatNumber(record.time[i - 1], 10) + " s then " +
                             formatNumber(record.time[i], 10) + " s)");
        if (!std::isfinite(record.height[i]))
            throw InputError(what + ": height sample " + std::to_string(i + 1) +
                             " (t = " + formatNumber(record.time[i]) + " s) is " +
                             formatNumber(record.height[i]));
    }
    if (record.channels.size() > 0) {
        if (static_cast<std::size_t>(record.channels.rows()) != n)
            throw InputError(what + ": the signals have " + std::to_string(record.channels.rows()) +
                             " rows for " + std::to_string(n) + " time samples");
        for (Eigen::Index j = 0; j < record.channels.cols(); ++j)
            for (Eigen::Index i = 0; i < record.channels.rows(); ++i)
                if (!std::isfinite(record.channels(i, j))) {
                    const std::string name = static_cast<std::size_t>(j) < record.signalNames.size()
                                                 ? record.signalNames[static_cast<std::size_t>(j)]
                                                 : "column " + std::to_string(j + 1);
                    throw InputError(what + ": signal " + name + " (column " +
                                     std::to_string(j + 1) + ") sample " + std::to_string(i + 1) +
                                     " is " + formatNumber(record.channels(i, j)));
                }
    }
}

double sampleInterval(const FlightRecord& record)
{
    if (record.time.size() < 2)
        return 0.0;
    std::vector<double> dt(record.time.size() - 1);
    for (std::size_t i = 1; i < record.time.size(); ++i)
        dt[i - 1] = record.time[i] - record.time[i - 1];
    const auto middle = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
    std::nth_element(dt.begin(), middle, dt.end());
    return *middle;
}

bool isUniformlySampled(const FlightRecord& record)
{
    const double median = sampleInterval(record);
    if (median <= 0.0)
        return false;
    for (std::size_t i = 1; i < record.time.size(); ++i)
        if (std::abs(record.time[i] - record.time[i - 1] - median) > kUniformRelTol * median)
            return false;
    return true;
}

FlightRecord readFlightFile(const std::string& path)
{
    OpenedFile file;
    openAndList(path, file);
    const matvar_t* chosen = nullptr;
    for (const auto& var : file.infos)
        if (isStructureWithTime(var.get()) &&
            (!chosen || std::string(var->name ? var->name : "") == "states"))
            chosen = var.get();
    if (!chosen) {
        if (file.infos.empty()) {
            const std::string why = detail::matioLog();
            throw InputError(fileLabel(path) + " holds no readable variable" +
                             (why.empty() ? std::string() : " (matio: " + why + ")"));
        }
        throw InputError(fileLabel(path) +
                         " has no Simulink 'Structure With Time' variable (a struct with fields "
                         "time and signals.values); it holds " +
                         inventory(file) + ". Pick the time and height signals instead");
    }
    const std::string name = chosen->name ? chosen->name : "states";
    VarHandle var = readVariable(path, file, chosen);
    const std::string prefix = fileLabel(path) + ": " + name;
    matvar_t* timeVar = field(var.get(), "time");
    matvar_t* signalsVar = field(var.get(), "signals");
    matvar_t* valuesVar = field(signalsVar, "values");
    if (!timeVar || !valuesVar)
        throw InputError(prefix + " lost its time or signals.values field while reading (damaged)");

    FlightRecord record;
    record.sourcePath = path;
    const std::vector<std::size_t> timeDims = dimsOf(timeVar);
    if (elementCount(timeVar) == 0)
        throw InputError(prefix + ".time is empty (" + describe(timeVar) +
                         "); a 'Structure' without time? Pick the time signal or a sample time");
    record.time = toVector(timeVar, 0, prefix + ".time");
    const Eigen::MatrixXd values = toMatrix(valuesVar, prefix + ".signals.values");
    const std::size_t n = record.time.size();
    if (values.size() == 0)
        throw InputError(prefix + ".signals.values is empty (" + describe(valuesVar) + ")");
    if (static_cast<std::size_t>(values.rows()) != n)
        throw InputError(prefix + ".signals.values is " + dimensionsText(dimsOf(valuesVar)) +
                         " but " + name + ".time has " + std::to_string(n) + " samples: expected " +
                         std::to_string(n) + " rows (N x 9)");
    if (values.cols() <= kLabHeightColumn)
        throw InputError(prefix + ".signals.values is " + dimensionsText(dimsOf(valuesVar)) +
                         ": the lab layout has 9 columns with the height h in column 9");
    record.channels = values;
    record.signalNames = labSignalNames();
    record.signalUnits = labSignalUnits();
    for (Eigen::Index j = static_cast<Eigen::Index>(record.signalNames.size()); j < values.cols();
         ++j) {
        record.signalNames.push_back("signal" + std::to_string(j + 1));
        record.signalUnits.push_back("");
    }
    if (values.cols() > kLabHeightColumn + 1)
        record.warnings.push_back(name + ".signals.values has " + std::to_string(values.cols()) +
                                  " columns; columns 1-9 are read as the lab layout");
    record.heightColumn = kLabHeightColumn;
    const Eigen::VectorXd h = values.col(kLabHeightColumn);
    record.height.assign(h.data(), h.data() + h.size());
    record.layout = "Simulink Structure With Time '" + name + "' (" + name + ".time, " + name +
                    ".signals.values " + dimensionsText(dimsOf(valuesVar)) + ", h = column 9)";
    validateFlightRecord(record, fileLabel(path));
    checkPlausibleFlight(record, fileLabel(path));
    addSamplingWarnings(record);
    return record;
}

namespace {

/// Resolves "a.b.c" in an opened file: reads top-level 'a', descends fields.
struct Resolved {
    VarHandle owner;         ///< the top-level variable (owns the field)
    matvar_t* var = nullptr; ///< the addressed variable or field
};

Resolved resolve(const std::string& path, OpenedFile& file, const std::string& ref)
{
    std::vector<std::string> parts;
    std::stringstream stream(ref);
    for (std::string part; std::getline(stream, part, '.');)
        parts.push_back(part);
    if (parts.empty() || parts.front().empty())
        throw InputError(fileLabel(path) + ": empty variable name");
    const matvar_t* info = nullptr;
    for (const auto& var : file.infos)
        if (var->name && parts.front() == var->name)
            info = var.get();
    if (!info)
        throw InputError(fileLabel(path) + " has no variable '" + parts.front() + "'; it holds " +
                         inventory(file));
    Resolved resolved;
    resolved.owner = readVariable(path, file, info);
    resolved.var = resolved.owner.get();
    std::string walked = parts.front();
    for (std::size_t i = 1; i < parts.size(); ++i) {
        if (resolved.var->class_type != MAT_C_STRUCT)
            throw InputError(fileLabel(path) + ": " + walked + " is a " + describe(resolved.var) +
                             ", not a struct, so it has no field '" + parts[i] + "'");
        if (elementCount(resolved.var) != 1)
            throw InputError(fileLabel(path) + ": " + walked + " is a " + describe(resolved.var) +
                             " struct array; only 1x1 structs can be addressed");
        matvar_t* next = field(resolved.var, parts[i].c_str());
        if (!next)
            throw InputError(fileLabel(path) + ": " + walked + " has no field '" + parts[i] + "'");
        resolved.var = next;
        walked += "." + parts[i];
    }
    return resolved;
}

std::string refText(const SignalRef& ref)
{
    return ref.column > 0 ? ref.path + ":" + std::to_string(ref.column) : ref.path;
}

} // namespace

FlightRecord readFlightFile(const std::string& path, const SignalSelection& selection)
{
    if (selection.height.path.empty())
        throw InputError(fileLabel(path) + ": no height signal selected");
    if (selection.time.path.empty() &&
        !(std::isfinite(selection.sampleTime) && selection.sampleTime > 0.0))
        throw InputError(fileLabel(path) + ": select a time signal or give a sample time > 0 s");
    OpenedFile file;
    openAndList(path, file);
    FlightRecord record;
    record.sourcePath = path;
    const std::string label = fileLabel(path) + ": ";

    const Resolved height = resolve(path, file, selection.height.path);
    record.height =
        toVector(height.var, selection.height.column, label + refText(selection.height));
    if (record.height.empty())
        throw InputError(label + refText(selection.height) + " is empty (" + describe(height.var) +
                         ")");
    const std::size_t n = record.height.size();

    if (selection.time.path.empty()) {
        record.time.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            record.time[i] = static_cast<double>(i) * selection.sampleTime;
    } else {
        const Resolved time = resolve(path, file, selection.time.path);
        record.time = toVector(time.var, selection.time.column, label + refText(selection.time));
        if (record.time.empty())
            throw InputError(label + refText(selection.time) + " is empty (" + describe(time.var) +
                             ")");
        if (record.time.size() != n)
            throw InputError(label + refText(selection.time) + " has " +
                             std::to_string(record.time.size()) + " samples but " +
                             refText(selection.height) + " has " + std::to_string(n));
    }

    // Signals: the named matrix, else the matrix the height came from, else the height alone.
    const std::string signalsPath = !selection.signalsPath.empty() ? selection.signalsPath
                                    : selection.height.column > 0  ? selection.height.path
                                                                   : std::string();
    if (!signalsPath.empty()) {
        const Resolved signals = resolve(path, file, signalsPath);
        record.channels = toMatrix(signals.var, label + signalsPath);
        if (static_cast<std::size_t>(record.channels.rows()) != n)
            throw InputError(label + signalsPath + " is " + dimensionsText(dimsOf(signals.var)) +
                             ": expected " + std::to_string(n) + " rows, one per sample");
        const bool lab =
            record.channels.cols() == static_cast<Eigen::Index>(labSignalNames().size());
        for (Eigen::Index j = 0; j < record.channels.cols(); ++j) {
            record.signalNames.push_back(lab ? labSignalNames()[static_cast<std::size_t>(j)]
                                             : signalsPath + "(:," + std::to_string(j + 1) + ")");
            record.signalUnits.push_back(lab ? labSignalUnits()[static_cast<std::size_t>(j)] : "");
        }
        if (signalsPath == selection.height.path && selection.height.column > 0) {
            record.heightColumn = selection.height.column - 1;
            record.signalNames[static_cast<std::size_t>(record.heightColumn)] = "h";
            record.signalUnits[static_cast<std::size_t>(record.heightColumn)] = "m";
        }
    } else {
        record.channels =
            Eigen::Map<const Eigen::VectorXd>(record.height.data(), static_cast<Eigen::Index>(n));
        record.signalNames = {"h"};
        record.signalUnits = {"m"};
        record.heightColumn = 0;
    }
    record.layout =
        "selected signals: time = " +
        (selection.time.path.empty() ? "k * " + formatNumber(selection.sampleTime) + " s"
                                     : refText(selection.time)) +
        ", height = " + refText(selection.height);
    validateFlightRecord(record, fileLabel(path));
    checkPlausibleFlight(record, fileLabel(path));
    addSamplingWarnings(record);
    return record;
}

void writeFlightFile(const std::string& path, const FlightRecord& record,
                     const MatWriteOptions& options)
{
    validateFlightRecord(record, "the flight to write to " + fileLabel(path));
    const std::size_t n = record.time.size();
    Eigen::MatrixXd values = record.channels;
    if (values.size() == 0)
        values =
            Eigen::Map<const Eigen::VectorXd>(record.height.data(), static_cast<Eigen::Index>(n));
    const std::size_t k = static_cast<std::size_t>(values.cols());
    const double dimensions = static_cast<double>(k);

    // v5 in this process; v7.3 converted from it by the helper (HDF5 stays out of here).
    const bool mat73 = options.version == MatVersion::Mat73;
    AtomicFile file(path);
    std::optional<AtomicFile> mat5;
    if (mat73)
        mat5.emplace(path);
    const std::string& temp = mat73 ? mat5->tempPath() : file.tempPath();
    detail::MatioLock lock;
    detail::clearMatioLog();
    MatHandle mat(Mat_CreateVer(temp.c_str(), nullptr, MAT_FT_MAT5));
    if (!mat)
        throw InputError("cannot write " + fileLabel(path) + ": matio cannot create it" +
                         (detail::matioLog().empty() ? "" : " (" + detail::matioLog() + ")"));

    const char* signalFields[] = {"values", "dimensions", "label", nullptr};
    std::size_t scalar[2] = {1, 1};
    VarHandle signals(Mat_VarCreateStruct2("signals", 2, scalar, signalFields));
    Mat_VarSetStructFieldByName(signals.get(), "values", 0,
                                createDouble("values", n, k, values.data()));
    Mat_VarSetStructFieldByName(signals.get(), "dimensions", 0,
                                createDouble("dimensions", 1, 1, &dimensions));
    Mat_VarSetStructFieldByName(signals.get(), "label", 0, createChar("label", ""));

    const char* stateFields[] = {"time", "signals", "blockName", nullptr};
    VarHandle states(Mat_VarCreateStruct2(options.variableName.c_str(), 2, scalar, stateFields));
    Mat_VarSetStructFieldByName(states.get(), "time", 0,
                                createDouble("time", n, 1, record.time.data()));
    Mat_VarSetStructFieldByName(states.get(), "signals", 0, signals.release());
    Mat_VarSetStructFieldByName(states.get(), "blockName", 0,
                                createChar("blockName", options.blockName));
    const matio_compression compression =
        options.compress && !mat73 ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE;
    const int status = Mat_VarWrite(mat.get(), states.get(), compression);
    const int closed = Mat_Close(mat.release());
    if (status != 0 || closed != 0)
        throw InputError("cannot write " + fileLabel(path) + ": " + writeFailureReason(temp));
    // matio ignores failed writes of v5 data: the file must hold every byte it declares.
    checkWrittenMat5(temp, path);
    if (mat73) {
        const std::string error = detail::writeMat73InHelper(temp, file.tempPath());
        const std::string reason = writeFailureReason(file.tempPath());
        if (!error.empty())
            throw InputError("cannot write " + fileLabel(path) + ": " + reason +
                             (error == reason ? "" : " (" + error + ")"));
    }
    file.commit();
}

} // namespace ardrone::io
