// What the figure builders share: reading the reference tables, sampling
// model functions, writing data files, and the gnuplot script's fixed frame
// (terminal, fonts, sizes: the same on every run, so the SVG is byte-stable).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "qwell/figures/figure.hpp"
#include "qwell/tables/reference_tables.hpp"

namespace qwell::figures {

// The figures' inputs: the reference tables at the digits they are committed
// with, and the paper's figure parameter sets (from the claims catalogue).
struct FigureInputs {
  std::vector<Table> tables;
  long digits = 25;  // the tables' significant digits
  std::vector<ParameterSet> parameter_sets;
  // The committed reference runs of Sec. 7 (tables/simulation/*.csv), by file
  // name, for Figs. 13-15; empty where they are not at hand.
  std::map<std::string, std::string> simulation;
  // The committed escape atlas (tables/atlas/*.csv), by file name, for the
  // atlas figure; empty where it is not at hand.
  std::map<std::string, std::string> atlas;
};

// A committed plain CSV file (tables/simulation, tables/atlas): '#' comment
// lines skipped, the first other line the header, no quoted fields.
struct CsvTable {
  std::string name;  // for messages
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  // The index of column c; throws std::runtime_error naming the file.
  std::size_t column(const std::string& c) const;
};
// Throws std::runtime_error on a row whose field count differs from the header's.
CsvTable parse_plain_csv(const std::string& name, const std::string& text);

// The table named `name`; throws std::logic_error if there is none.
const Table& table(const FigureInputs& in, const std::string& name);
// The index of column `name`; throws std::logic_error if there is none.
std::size_t column(const Table& t, const std::string& name);
// The cell of `column_name` in the row whose first cell is `key`.
const std::string& cell(const Table& t, const std::string& key, const std::string& column_name);
// The parameter set a caption uses ("Fig. 5"); throws std::logic_error.
const ParameterSet& parameter_set(const FigureInputs& in, const std::string& source);

// A qwell eval call ("J(0.25)") rounded correctly to `digits` digits; throws
// std::runtime_error if it does not certify.
std::string sample(const std::string& call, long digits);

// Exact decimals start + i*step (all scaled by 10^scale), i = 0.. while <= stop.
std::vector<std::string> decimal_steps(long start, long stop, long step, int scale);

// A data file: '#' comment lines, a '# columns:' line, then rows of
// whitespace-separated fields in blocks separated by two blank lines (gnuplot's `index`), each block
// preceded by a '# block i: <name>' comment.
struct DataBlock {
  std::string name;
  std::vector<std::vector<std::string>> rows;
};
DataFile data_file(const std::string& name, const std::vector<std::string>& comments,
                   const std::vector<std::string>& columns, const std::vector<DataBlock>& blocks);

// The script's opening lines: comments, terminal by `format`, output file,
// CSV input, and a two-line title (the figure's title, then "data: ...").
std::string script_frame(const Figure& figure, int width, int height);

// `text` with gnuplot enhanced-text specials (_ ^ { } @ & ~ \) escaped.
std::string literal(const std::string& text);

}  // namespace qwell::figures
