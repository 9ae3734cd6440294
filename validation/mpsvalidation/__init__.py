"""mpsvalidation: the shared code of the validation studies and their tests.

Put validation/ on PYTHONPATH (Make/foamEnvironment does) and

    from mpsvalidation import foamio, metrics, reference, tables, figures

Shared modules (no study imports another study; each imports these):
  foamio        readers of both solvers' ASCII output: time folders, probes,
                fields, the lagrangian cloud, dictionary entries, logs
  metrics       the measures on plain arrays: moving average, impact onset
                and first peak, RMS against a record, arrival at a wall,
                surge front, gauge crest, Pareto front
  reference     the records in validation/referenceData
  tables        fmt, write_csv, md_table: how numbers are printed
  figures       pyplot on Agg, readable log ticks, saving
  cases         tutorial copies: copy, edit with foamDictionary, run status
  runner        run prepared copies one at a time, timed; a shell step
                with Open MPI's environment; the machine's load
  decomposition a two-part `method manual` decomposition cut at x = X
  mpsSchemes    the MPS scheme combinations and how a case is set to one
  damBreakTank  Koshizuka & Oka's dam break: front, wall pressure
  zhouTank      Zhou/Buchner's dam break: wall pressure against Buchner
  schemeCases   the three cases a scheme is measured on (A, B, C)
  perturbedStart a tank at rest started from a disturbed lattice
  damBreakRuns  the dam break as a study run: methods, setup, measure
  gauges        surface gauges and wall impact of the breaking-wave flume
  flumeCase     one flume run read and measured (MPS or VOF)
  tutorialSizes a tutorial pair run at several spacings / cell sizes
  flumeRuns     the seed flume at several sizes: setup, measure, reference
  runup         the run-up on a beach read from both twins, against Synolakis
  runupRuns     the run-up beach at several sizes: measure, report section
  vofSurface, pointClusters   the step sweep's jet test on VOF fields

The studies are modules of mpsvalidation.studies, run by
`python3 -m mpsvalidation STUDY ACTION ...` (see studies/__init__.py).
"""
