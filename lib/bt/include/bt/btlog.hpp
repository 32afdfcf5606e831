#pragma once
// BehaviorTree.CPP v4 FileLogger2 logs (".btlog", the file Groot2 replays), written from a TickTrace.
// Layout (little-endian), as BehaviorTree.CPP's bt_file_logger_v2 writes it:
//   "BTCPP4-FileLogger2" (18 bytes), protocol version (1 byte, = 1), XML size N (int32), the tree's XML
//   (N bytes; every node carries its uid in `_uid`, every <BehaviorTree> its `_fullpath`), the first
//   timestamp (int64, microseconds since the epoch), then one 9-byte record per transition: microseconds
//   since the first timestamp (6 bytes), node uid (uint16), new status (uint8: 0 IDLE, 1 RUNNING, 2 SUCCESS,
//   3 FAILURE).
// BehaviorTree.CPP numbers nodes from 1 in depth-first order; ours from 0, so a file uid is ours + 1.
#include <cstdint>
#include <string>
#include <vector>

#include "bt/trace.hpp"
#include "bt/tree.hpp"

namespace bt {

struct BtLogRecord {
  std::uint64_t t_us = 0;  ///< since the log's first timestamp
  std::uint16_t uid = 0;   ///< BehaviorTree.CPP's uid (ours + 1)
  Status status = Status::Idle;
};

struct BtLog {
  std::string xml;
  std::int64_t first_timestamp_us = 0;
  std::vector<BtLogRecord> records;
};

/// The tree as BehaviorTree.CPP's WriteTreeToXML(tree, add_metadata = true) would write it: one
/// <BehaviorTree> per tree instance (a SubTree's children in their own, `_fullpath` = its path), and a
/// <TreeNodesModel> naming the category of every leaf and decorator type.
std::string btLogTreeXml(const Tree& tree);

/// The file's bytes for `transitions` of `tree` (tree time t_s ≥ 0 becomes microseconds after
/// `first_timestamp_us`). Throws std::invalid_argument for a negative time or a tree of 65535+ nodes.
std::string encodeBtLog(const Tree& tree, const std::vector<Transition>& transitions, std::int64_t first_timestamp_us);

/// Reads a .btlog. Throws common::InputError naming the file and the byte offset of what is wrong.
BtLog readBtLog(const std::string& path);

}  // namespace bt
