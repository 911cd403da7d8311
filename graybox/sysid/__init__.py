"""System identification: fit the model kinds on data and report them (``graybox sysid``).

``pipeline`` fits and evaluates (pure), ``report`` holds the typed report, ``files`` and
``plots`` write a run folder's files, ``load`` rebuilds fitted models, ``api`` gives the kinds
as objects (``graybox.NMOE.from_spec``).
"""
