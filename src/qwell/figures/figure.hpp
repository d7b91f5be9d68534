// A figure of the paper as qwell redraws it: the data files it plots and the
// gnuplot script that draws them. Every number drawn is in a data file, taken
// from a reference table or sampled from a qwell model function; the script
// holds only styling (sizes, colours, labels) and file names.
#pragma once

#include <string>
#include <vector>

namespace qwell {

struct DataFile {
  std::string name;     // "fig11_envelope.dat", written beside the script
  std::string content;  // '#' comment lines (source, grade, columns), then CSV
};

struct Figure {
  std::string id;       // "fig11": the command-line name and the file stem
  std::string title;    // "Fig. 11: escape envelope"
  std::string caption;  // one line, naming the data it is drawn from
  std::vector<DataFile> data;
  // Draws `<id>.svg` or `<id>.png` from the data files in the current
  // directory, choosing by the gnuplot variable `format` ("svg" unless set:
  // gnuplot -e "format='png'" fig11.gp).
  std::string script;
};

}  // namespace qwell
