// A search job's journal (search.journal): one YAML flow map per decision of
// Algorithm 1, appended as the search goes; a line cut short by a kill ends
// the readable part (that step reruns).
#pragma once

#include <string>
#include <vector>

#include "obspace/search/search.h"

namespace obspace {

// One decision as its journal line (newline included).
std::string JournalLine(const SearchStep& st);

// The decisions of a journal file, in order; missing file: none.
std::vector<SearchStep> ReadJournal(const std::string& path);

}  // namespace obspace
