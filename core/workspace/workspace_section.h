#pragma once
/// \file The validating reader of one JSON object of a workspace file (core/workspace/workspace.h
/// and core/workspace/workspace_identification.h): every refusal names the source and the field
/// path
/// ("lab.json: field 'rootLocus.padeOrder' must be an integer in 0..10 (got 12)").
#include <nlohmann/json.hpp>

#include <cstddef>
#include <set>
#include <string>
#include <vector>

namespace ardrone::io {

/// "a.b" from "a" and "b" ("b" alone when `path` is empty, "a" when `key` is).
std::string joinFieldPath(const std::string& path, const std::string& key);
/// The value as JSON text, cut after 60 characters.
std::string shortJsonValue(const nlohmann::json& value);

class WorkspaceSection {
public:
    WorkspaceSection(const nlohmann::json& object, std::string source, std::string path);

    /// Refuses keys outside `known` (a typo must not pass silently).
    void onlyKeys(const std::set<std::string>& known) const;
    const nlohmann::json* find(const std::string& key) const;
    /// `find`, or InputError "... is missing".
    const nlohmann::json& required(const std::string& key) const;

    std::string label(const std::string& key) const;
    std::string path(const std::string& key) const { return joinFieldPath(m_path, key); }
    const std::string& source() const { return m_source; }

    [[noreturn]] void refuse(const std::string& key, const std::string& what,
                             const nlohmann::json& got) const;

    /// A finite number in [low, high] (open at `low` when `lowOpen`).
    void number(const std::string& key, double& out, double low, double high,
                bool lowOpen = false) const;
    void integer(const std::string& key, int& out, int low, int high) const;
    void boolean(const std::string& key, bool& out) const;
    void text(const std::string& key, std::string& out) const;
    /// A string of at most kMaxWorkspaceTextLength characters and without NUL.
    std::string checkedText(const std::string& key, const nlohmann::json& value) const;
    /// An array of at most `maxItems` entries (refused naming the limit).
    void checkArray(const std::string& key, const nlohmann::json& value, std::size_t maxItems,
                    const std::string& items) const;
    /// One of `allowed`.
    void choice(const std::string& key, std::string& out,
                const std::vector<std::string>& allowed) const;
    void textArray(const std::string& key, std::vector<std::string>& out,
                   std::size_t maxItems) const;

    /// An array of objects, each read by `read(section)`.
    template <typename Read>
    void objectArray(const std::string& key, std::size_t maxItems, Read read) const
    {
        const nlohmann::json* value = find(key);
        if (!value)
            return;
        checkArray(key, *value, maxItems, "objects");
        for (std::size_t i = 0; i < value->size(); ++i) {
            const std::string itemKey = key + "[" + std::to_string(i) + "]";
            const nlohmann::json& item = (*value)[i];
            if (!item.is_object())
                refuse(itemKey, "an object", item);
            read(WorkspaceSection(item, m_source, joinFieldPath(m_path, itemKey)));
        }
    }

    /// The sub-object `key`, or nullptr when absent (its fields then keep their defaults).
    const nlohmann::json* object(const std::string& key) const;
    /// The sub-object `key` as a section, or InputError "... is missing".
    WorkspaceSection child(const std::string& key) const;

private:
    const nlohmann::json& m_object;
    std::string m_source;
    std::string m_path;
};

} // namespace ardrone::io
