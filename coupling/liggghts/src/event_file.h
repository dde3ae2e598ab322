/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    One rank's event file of fix collision/events (docs/formats.md): a JSON
    header line that describes the file (format, version, record layout, the
    event kinds, and what the fix adds), then packed little-endian records of
    RECORD_BYTES each. The file is <path>.part until finish() renames it.

    Records are buffered and written by flush(); the size of the file after
    a flush is its committed size. Records appended after that and flushed
    by flushTail() (the contacts still open at the end of a run) are a tail
    that the next flush removes first (dropTail()): a coupled solver runs
    LIGGGHTS once per coupling step with "pre no", which skips the set-up
    hooks, so the tail cannot wait for the next run's set-up to be removed
    (it used to pile up, one copy per coupling step); a run read from a restart
    file continues the file at the committed size of its checkpoint
    (resume()).

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_EVENT_FILE_H
#define LMP_EVENT_FILE_H

#include <stdio.h>
#include <string>
#include <vector>
#include "pointers.h"

namespace LAMMPS_NS {

class EventFile : protected Pointers {
 public:
  struct Record {
    int kind, flags, idI, idJ;
    double time;
    double x[3], v[3];
    double diameterI, value1, value2, value3;
  };
  static const int RECORD_BYTES = 60;

  EventFile(class LAMMPS *lmp, const std::string &path);
  ~EventFile();

  // a new file; fields: more header entries ("\"key\": value, ..."), or empty
  void create(const std::string &fields);
  void resume(long committed);
  void append(const Record &rec);
  void flush();
  void flushIfFull();
  void flushTail();
  void dropTail();
  // a clean end: close, and rename the file from .part unless the run is incomplete
  void finish(bool complete);

  bool isOpen() const { return file_ != NULL; }
  long committed() const { return committed_; }

 private:
  std::string path_;
  FILE *file_;
  long committed_;
  bool tailPending_;  // a tail was written after committed_
  std::vector<unsigned char> buffer_;

  std::string partPath() const { return path_ + ".part"; }
};

}

#endif
