#pragma once
// The order in which a JSON file writes the keys of one of its objects. common::Json (nlohmann::json)
// keeps object keys sorted, which is right for lookups and for byte-stable output, but loses the order
// a user wrote — and some orders mean something (the axes of a sweep: the last one varies fastest).
#include <string>
#include <vector>

namespace common {

/// The keys of the object at `json_pointer` (RFC 6901, e.g. "/sweep"; "" is the whole document) in the
/// file at `path`, in the order the file writes them. Empty when there is no object at that place.
/// Throws InputError for an unreadable file or a syntax error, like readJsonFile.
std::vector<std::string> keysInFileOrder(const std::string& path, const std::string& json_pointer);

/// `keys` (e.g. a sorted common::Json object's keys) arranged in the order of `file_order`; keys the file
/// does not name (added by --set, say) follow, in their given order. Keys of `file_order` not in `keys`
/// are dropped.
std::vector<std::string> arrangeInOrder(const std::vector<std::string>& keys, const std::vector<std::string>& file_order);

}  // namespace common
