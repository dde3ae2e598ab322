"""Seed 000's DEM-only shotcrete scene: mortar and aggregate shot onto a particle wall.

The scene (``cases/mortarAggregateShooting``, docs/seed000.md) is set up from its
``caseParameters`` by the modules of this package:

- :mod:`casesetup.shooting.mix`: the mix of seed 000 Table 1, densities and the two
  particle kinds' gradings;
- :mod:`casesetup.shooting.plan`: velocity from the shooting pressure, the shooting
  segments' period and mass, run length, the DEM box;
- :mod:`casesetup.shooting.contacts`: the linear contact family's tables per type pair
  and the time-step check;
- :mod:`casesetup.shooting.particles`: the target wall and the segments' particles,
  written as LIGGGHTS data files;
- :mod:`casesetup.shooting.variables`: the derived LIGGGHTS variables
  (``python -m casesetup dem-variables``).

``python -m casesetup.shooting prepare CASE`` checks the time step and writes the data
files; ``check CASE`` only checks.
"""
