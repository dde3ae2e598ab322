"""Post-processing of seed 000's shooting scene (``cases/mortarAggregateShooting``).

- :mod:`.dumps`: the scene's LIGGGHTS text dumps (zone, contacts, final state);
- :mod:`.outcome`: arrival, rebound and deposit of every particle, rebound ratios;
- :mod:`.deposit`: composition, porosity and build-up thickness of the deposit, and
  falling blocks.

The report section is :mod:`postprocessing.sections.shooting_section`; every metric is
defined in the docstring of the function that computes it (docs/seed000.md section 5).
"""
