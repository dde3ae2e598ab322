/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.
    dump particles/vtk (see dump_particles_vtk.h and docs/formats.md).

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#include "dump_particles_vtk.h"

#include <stdio.h>
#include <string.h>
#include <algorithm>
#include <sstream>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_atom.h"
#include "shotcrete_model_params.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {

// id, type, x y z, diameter, velocity, angular velocity, nBonds
enum { ID = 0, TYPE, X, DIAMETER = X + 3, V, OMEGA = V + 3, NBONDS = OMEGA + 3, SIZE_ONE };

struct ById
{
    const double *values;
    bool operator()(int a, int b) const { return values[a * SIZE_ONE + ID] < values[b * SIZE_ONE + ID]; }
};

}  // namespace

DumpParticlesVTK::DumpParticlesVTK(LAMMPS *lmp, int narg, char **arg) :
    Dump(lmp, narg, arg),
    bondCount_(NULL)
{
    if (narg != 5) error->all(FLERR, "dump particles/vtk: usage is dump ID group particles/vtk N file_*.vtk");
    if (!multifile || multiproc)
        error->all(FLERR, "dump particles/vtk: the file name needs one '*' (the step) and no '%'");
    if (!atom->radius_flag || !atom->omega_flag)
        error->all(FLERR, "dump particles/vtk needs atom_style granular (radius, omega)");
    size_one = SIZE_ONE;
}

void DumpParticlesVTK::init_style()
{
    bondCount_ = SHOTCRETE_PARAMS::findBondCount(lmp);
}

std::string DumpParticlesVTK::snapshotName() const
{
    const std::string pattern(filename);
    const size_t star = pattern.find('*');
    char step[32];
    snprintf(step, sizeof(step), "%010lld", static_cast<long long>(update->ntimestep));
    return pattern.substr(0, star) + step + pattern.substr(star + 1);
}

void DumpParticlesVTK::write()
{
    const int nlocal = atom->nlocal;
    const int *mask = atom->mask;
    local_.clear();
    for (int i = 0; i < nlocal; i++)
    {
        if (!(mask[i] & groupbit)) continue;
        const double row[SIZE_ONE] = {
            double(atom->tag[i]), double(atom->type[i]),
            atom->x[i][0], atom->x[i][1], atom->x[i][2], 2.0 * atom->radius[i],
            atom->v[i][0], atom->v[i][1], atom->v[i][2],
            atom->omega[i][0], atom->omega[i][1], atom->omega[i][2],
            double(SHOTCRETE_PARAMS::intactBonds(lmp, bondCount_, i))};
        local_.insert(local_.end(), row, row + SIZE_ONE);
    }

    const int nvalues = int(local_.size());
    std::vector<int> counts(nprocs), displs(nprocs);
    MPI_Gather(&nvalues, 1, MPI_INT, &counts[0], 1, MPI_INT, 0, world);
    int total = 0;
    if (me == 0)
        for (int p = 0; p < nprocs; p++)
        {
            displs[p] = total;
            total += counts[p];
        }
    all_.resize(std::max(total, 1));
    MPI_Gatherv(local_.empty() ? NULL : &local_[0], nvalues, MPI_DOUBLE,
                &all_[0], &counts[0], &displs[0], MPI_DOUBLE, 0, world);
    if (me == 0) writeFile(snapshotName(), total / SIZE_ONE, &all_[0]);
}

void DumpParticlesVTK::writeFile(const std::string &name, int n, const double *values) const
{
    std::vector<int> order(n);
    for (int k = 0; k < n; k++) order[k] = k;
    ById byId = {values};
    std::sort(order.begin(), order.end(), byId);

    const std::string part = name + ".part";
    FILE *f = fopen(part.c_str(), "w");
    if (!f) error->one(FLERR, ("dump particles/vtk: cannot open " + part).c_str());

    fprintf(f, "# vtk DataFile Version 3.0\nshotcrete-cfd-dem particles, step " BIGINT_FORMAT "\nASCII\n",
            update->ntimestep);
    fprintf(f, "DATASET POLYDATA\nFIELD FieldData 2\nTIME 1 1 double\n%.17g\nSTEP 1 1 int\n" BIGINT_FORMAT "\n",
            update->get_cur_time(), update->ntimestep);
    fprintf(f, "POINTS %d float\n", n);
    for (int k = 0; k < n; k++)
    {
        const double *p = &values[order[k] * SIZE_ONE];
        fprintf(f, "%.9g %.9g %.9g\n", p[X], p[X + 1], p[X + 2]);
    }
    // an empty snapshot ends after POINTS 0, as VTK's own writer does (its reader
    // refuses "VERTICES 0 0")
    if (n > 0)
    {
        fprintf(f, "VERTICES %d %d\n", n, 2 * n);
        for (int k = 0; k < n; k++) fprintf(f, "1 %d\n", k);

        fprintf(f, "POINT_DATA %d\n", n);
        const char *const intArrays[3] = {"id", "type", "nBonds"};
        const int intColumns[3] = {ID, TYPE, NBONDS};
        for (int a = 0; a < 3; a++)
        {
            fprintf(f, "SCALARS %s int 1\nLOOKUP_TABLE default\n", intArrays[a]);
            for (int k = 0; k < n; k++) fprintf(f, "%d\n", int(values[order[k] * SIZE_ONE + intColumns[a]]));
        }
        fprintf(f, "SCALARS diameter float 1\nLOOKUP_TABLE default\n");
        for (int k = 0; k < n; k++) fprintf(f, "%.9g\n", values[order[k] * SIZE_ONE + DIAMETER]);
        const char *const vectorArrays[2] = {"velocity", "angularVelocity"};
        const int vectorColumns[2] = {V, OMEGA};
        for (int a = 0; a < 2; a++)
        {
            fprintf(f, "VECTORS %s float\n", vectorArrays[a]);
            for (int k = 0; k < n; k++)
            {
                const double *p = &values[order[k] * SIZE_ONE + vectorColumns[a]];
                fprintf(f, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
            }
        }
    }
    const bool ok = ferror(f) == 0;
    if (fclose(f) != 0 || !ok || rename(part.c_str(), name.c_str()) != 0)
        error->one(FLERR, ("dump particles/vtk: cannot write " + name).c_str());
}
