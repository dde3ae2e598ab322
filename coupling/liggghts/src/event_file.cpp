/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.
    The event file of fix collision/events (see event_file.h).

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#include "event_file.h"

#include <errno.h>
#include <stdint.h>
#include <sys/stat.h>
#include <unistd.h>
#include <sstream>
#include "collision_event_kinds.h"
#include "comm.h"
#include "error.h"

using namespace LAMMPS_NS;

namespace {

const size_t FLUSH_BYTES = 1 << 18;

// the record layout of docs/formats.md, as numpy dtypes; append() packs in this order
const char *const RECORD_LAYOUT =
    "[[\"kind\", \"<u2\"], [\"flags\", \"<u2\"], [\"idI\", \"<i4\"], [\"idJ\", \"<i4\"], "
    "[\"time\", \"<f8\"], [\"x\", \"<f4\"], [\"y\", \"<f4\"], [\"z\", \"<f4\"], "
    "[\"vx\", \"<f4\"], [\"vy\", \"<f4\"], [\"vz\", \"<f4\"], [\"diameterI\", \"<f4\"], "
    "[\"value1\", \"<f4\"], [\"value2\", \"<f4\"], [\"value3\", \"<f4\"]]";

template <typename T>
inline void put(std::vector<unsigned char> &buf, T value)
{
    const unsigned char *p = reinterpret_cast<const unsigned char *>(&value);
    buf.insert(buf.end(), p, p + sizeof(T));
}

bool makeDirectories(const std::string &path)
{
    for (size_t pos = path.find('/', 1); pos != std::string::npos; pos = path.find('/', pos + 1))
    {
        const std::string dir = path.substr(0, pos);
        if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) return false;
    }
    return true;
}

}  // namespace

/* ---------------------------------------------------------------------- */

EventFile::EventFile(LAMMPS *lmp, const std::string &path) :
    Pointers(lmp), path_(path), file_(NULL), committed_(0), tailPending_(false)
{
}

EventFile::~EventFile()
{
    if (file_) fclose(file_);
}

void EventFile::create(const std::string &fields)
{
    if (!makeDirectories(path_))
        error->one(FLERR, ("fix collision/events: cannot create the directory of " + path_).c_str());
    unlink(path_.c_str());  // a finished file of an earlier run must not look like this run's
    file_ = fopen(partPath().c_str(), "wb");
    if (!file_) error->one(FLERR, ("fix collision/events: cannot open " + partPath()).c_str());

    std::ostringstream h;
    h << "{\"format\": \"shotcrete-events\", \"version\": 1, \"rank\": " << comm->me
      << ", \"nRanks\": " << comm->nprocs << ", \"record\": " << RECORD_LAYOUT
      << ", \"kinds\": " << CollisionEventKinds::json();
    if (!fields.empty()) h << ", " << fields;
    h << "}\n";
    const std::string header = h.str();
    fwrite(header.data(), 1, header.size(), file_);
    fflush(file_);
    committed_ = ftell(file_);
}

// the file of a run read from a restart file: as it was at the checkpoint
void EventFile::resume(long committed)
{
    const std::string part = partPath();
    // a run that ended cleanly renamed its file; it goes on now
    if (access(part.c_str(), F_OK) != 0 && access(path_.c_str(), F_OK) == 0 &&
        rename(path_.c_str(), part.c_str()) != 0)
        error->one(FLERR, ("fix collision/events: cannot rename " + path_ + " to resume it").c_str());
    file_ = fopen(part.c_str(), "r+b");
    if (!file_) error->one(FLERR, ("fix collision/events: cannot open " + part + " to resume it").c_str());
    fseek(file_, 0, SEEK_END);
    if (ftell(file_) < committed)
    {
        std::ostringstream msg;
        msg << "fix collision/events: " << part << " has " << ftell(file_) << " bytes, the restart file"
            << " expects at least " << committed << ": not the event file of this checkpoint";
        error->one(FLERR, msg.str().c_str());
    }
    committed_ = committed;
    dropTail();
}

void EventFile::append(const Record &rec)
{
    const size_t start = buffer_.size();
    put<uint16_t>(buffer_, uint16_t(rec.kind));
    put<uint16_t>(buffer_, uint16_t(rec.flags));
    put<int32_t>(buffer_, int32_t(rec.idI));
    put<int32_t>(buffer_, int32_t(rec.idJ));
    put<double>(buffer_, rec.time);
    for (int k = 0; k < 3; k++) put<float>(buffer_, float(rec.x[k]));
    for (int k = 0; k < 3; k++) put<float>(buffer_, float(rec.v[k]));
    put<float>(buffer_, float(rec.diameterI));
    put<float>(buffer_, float(rec.value1));
    put<float>(buffer_, float(rec.value2));
    put<float>(buffer_, float(rec.value3));
    if (buffer_.size() - start != size_t(RECORD_BYTES)) error->one(FLERR, "internal error: event record size");
}

void EventFile::flush()
{
    if (!file_) return;
    if (tailPending_) dropTail();
    if (!buffer_.empty()) fwrite(&buffer_[0], 1, buffer_.size(), file_);
    buffer_.clear();
    fflush(file_);
    committed_ = ftell(file_);
}

void EventFile::flushIfFull()
{
    if (buffer_.size() > FLUSH_BYTES) flush();
}

void EventFile::flushTail()
{
    // the buffer holds the open contacts only (the caller flushed the ended ones)
    if (tailPending_) dropTail();
    const long committed = committed_;
    if (!buffer_.empty()) fwrite(&buffer_[0], 1, buffer_.size(), file_);
    buffer_.clear();
    fflush(file_);
    committed_ = committed;
    tailPending_ = true;
}

void EventFile::dropTail()
{
    if (!file_) return;
    fflush(file_);
    if (ftruncate(fileno(file_), committed_) != 0)
        error->one(FLERR, "fix collision/events: cannot truncate the event file");
    fseek(file_, committed_, SEEK_SET);
    tailPending_ = false;
}

void EventFile::finish(bool complete)
{
    if (!file_) return;
    if (!buffer_.empty()) flush();  // an empty buffer keeps the tail of the last run
    fclose(file_);
    file_ = NULL;
    if (!complete) return;
    if (rename(partPath().c_str(), path_.c_str()) != 0)
        error->warning(FLERR, ("fix collision/events: could not rename " + partPath()).c_str());
}
