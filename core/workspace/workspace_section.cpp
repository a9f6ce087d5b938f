#include "core/workspace/workspace_section.h"

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/workspace/workspace.h"

#include <cmath>
#include <optional>
#include <sstream>

namespace ardrone::io {

using nlohmann::json;

std::string joinFieldPath(const std::string& path, const std::string& key)
{
    if (key.empty())
        return path;
    return path.empty() ? key : path + "." + key;
}

std::string shortJsonValue(const json& value)
{
    std::string text = value.dump();
    constexpr std::size_t kMaxShown = 60;
    if (text.size() > kMaxShown)
        text = text.substr(0, kMaxShown) + "...";
    return text;
}

WorkspaceSection::WorkspaceSection(const json& object, std::string source, std::string path)
    : m_object(object), m_source(std::move(source)), m_path(std::move(path))
{
}

void WorkspaceSection::onlyKeys(const std::set<std::string>& known) const
{
    for (const auto& item : m_object.items()) {
        if (known.count(item.key()) != 0)
            continue;
        std::string list;
        for (const std::string& k : known)
            list += (list.empty() ? "" : ", ") + k;
        throw InputError(label(item.key()) + " is not a workspace field (known here: " + list +
                         ")");
    }
}

const json* WorkspaceSection::find(const std::string& key) const
{
    const auto it = m_object.find(key);
    return it == m_object.end() ? nullptr : &*it;
}

const json& WorkspaceSection::required(const std::string& key) const
{
    const json* value = find(key);
    if (!value)
        throw InputError(label(key) + " is missing");
    return *value;
}

std::string WorkspaceSection::label(const std::string& key) const
{
    return m_source + ": field '" + joinFieldPath(m_path, key) + "'";
}

void WorkspaceSection::refuse(const std::string& key, const std::string& what,
                              const json& got) const
{
    const std::string shown = got.is_number() || got.is_boolean() || got.is_string()
                                  ? shortJsonValue(got)
                                  : std::string(got.type_name());
    throw InputError(label(key) + " must be " + what + " (got " + shown + ")");
}

void WorkspaceSection::number(const std::string& key, double& out, double low, double high,
                              bool lowOpen) const
{
    const json* value = find(key);
    if (!value)
        return;
    std::ostringstream what;
    what << "a number in " << (lowOpen ? "(" : "[") << low << ", " << high << "]";
    if (!value->is_number())
        refuse(key, what.str(), *value);
    const double x = value->get<double>();
    if (!std::isfinite(x) || x < low || x > high || (lowOpen && x == low))
        refuse(key, what.str(), *value);
    out = x;
}

void WorkspaceSection::integer(const std::string& key, int& out, int low, int high) const
{
    const json* value = find(key);
    if (!value)
        return;
    const std::string what = "an integer in " + std::to_string(low) + ".." + std::to_string(high);
    const std::optional<long long> x = jsonInteger(*value, low, high);
    if (!x)
        refuse(key, what, *value);
    out = int(*x);
}

void WorkspaceSection::boolean(const std::string& key, bool& out) const
{
    const json* value = find(key);
    if (!value)
        return;
    if (!value->is_boolean())
        refuse(key, "true or false", *value);
    out = value->get<bool>();
}

void WorkspaceSection::text(const std::string& key, std::string& out) const
{
    const json* value = find(key);
    if (!value)
        return;
    out = checkedText(key, *value);
}

std::string WorkspaceSection::checkedText(const std::string& key, const json& value) const
{
    const std::string what =
        "a string of at most " + std::to_string(kMaxWorkspaceTextLength) + " characters";
    if (!value.is_string() || value.get_ref<const std::string&>().size() > kMaxWorkspaceTextLength)
        refuse(key, what,
               value.is_string() ? json(value.get_ref<const std::string&>().size()) : value);
    // A path "a\u0000b" would be opened as "a": refused, never cut.
    if (const auto nul = value.get_ref<const std::string&>().find('\0'); nul != std::string::npos)
        throw InputError(label(key) +
                         " must be a string without NUL characters (one at character " +
                         std::to_string(nul + 1) + ")");
    return value.get<std::string>();
}

void WorkspaceSection::checkArray(const std::string& key, const json& value, std::size_t maxItems,
                                  const std::string& items) const
{
    const std::string what = "an array of at most " + std::to_string(maxItems) + " " + items;
    if (!value.is_array())
        refuse(key, what, value);
    if (value.size() > maxItems)
        throw InputError(label(key) + " must be " + what + " (got " + std::to_string(value.size()) +
                         ")");
}

void WorkspaceSection::choice(const std::string& key, std::string& out,
                              const std::vector<std::string>& allowed) const
{
    const json* value = find(key);
    if (!value)
        return;
    std::string what = "one of";
    for (const std::string& a : allowed)
        what += " \"" + a + "\"";
    if (!value->is_string())
        refuse(key, what, *value);
    const std::string got = value->get<std::string>();
    for (const std::string& a : allowed)
        if (got == a) {
            out = got;
            return;
        }
    refuse(key, what, *value);
}

void WorkspaceSection::textArray(const std::string& key, std::vector<std::string>& out,
                                 std::size_t maxItems) const
{
    const json* value = find(key);
    if (!value)
        return;
    checkArray(key, *value, maxItems, "strings");
    std::vector<std::string> result;
    for (std::size_t i = 0; i < value->size(); ++i)
        result.push_back(checkedText(key + "[" + std::to_string(i) + "]", (*value)[i]));
    out = std::move(result);
}

const json* WorkspaceSection::object(const std::string& key) const
{
    const json* value = find(key);
    if (value && !value->is_object())
        refuse(key, "an object", *value);
    return value;
}

WorkspaceSection WorkspaceSection::child(const std::string& key) const
{
    const json& value = required(key);
    if (!value.is_object())
        refuse(key, "an object", value);
    return WorkspaceSection(value, m_source, path(key));
}

} // namespace ardrone::io
