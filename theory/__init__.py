"""SymPy derivations behind granf (installed as ``granf.derivation``).

Data flows one way: these derivations generate the code committed under
``granf/`` (see :mod:`.codegen`), which the numeric solvers import. Nothing in
``granf`` imports this package except the commands that regenerate or extend
the theory (``granf derive``, ``granf series --exact``).
"""
