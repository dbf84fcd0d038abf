#pragma once
// A history.csv the CLI wrote: its first comment line, the column names and the rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sailtank::test {

struct History {
    std::string source;  // the first comment line
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    std::vector<std::string> lines;  // data lines as written
    std::vector<double> column(const std::string& name) const {
        const auto it = std::find(columns.begin(), columns.end(), name);
        EXPECT_NE(it, columns.end()) << name;
        std::vector<double> v;
        for (const auto& r : rows) v.push_back(r.at(it - columns.begin()));
        return v;
    }
};

inline History readHistory(const std::filesystem::path& p) {
    std::ifstream in(p);
    History h;
    std::string line;
    while (std::getline(in, line)) {
        if (line.starts_with("#")) {
            if (h.source.empty()) h.source = line;
            continue;
        }
        std::stringstream ss(line);
        std::string cell;
        if (h.columns.empty()) {
            while (std::getline(ss, cell, ',')) h.columns.push_back(cell);
            continue;
        }
        h.lines.push_back(line);
        std::vector<double> row;
        while (std::getline(ss, cell, ','))
            row.push_back(cell.front() == '"' ? 0.0 : std::stod(cell));
        h.rows.push_back(row);
    }
    return h;
}

}  // namespace sailtank::test
