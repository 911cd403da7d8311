"""System identification: fit the model kinds on data and report them (``graybox sysid``).

``run`` is the CLI's run as a function (simulate missing data, fit, write the run folder);
``pipeline`` fits and evaluates (pure), ``report`` holds the typed report, ``outputs``,
``files``, ``identified_mjcf`` and ``plots`` write a run folder's files, ``load`` rebuilds
fitted models, ``api`` gives the kinds as objects (``graybox.NMOE.from_spec``).
"""
