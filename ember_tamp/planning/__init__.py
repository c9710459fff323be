"""Task planning over the EMBER domain: reading PDDL, checking it, and planning fast.

- :mod:`.sexpr` reads PDDL text into s-expressions that remember their line numbers.
- :mod:`.domain` is the symbolic model of a domain (types, predicates, actions), with no solver.
- :mod:`.lint` holds a problem file against its domain and reports every mistake at once.
- :mod:`.engines` are the search back-ends, found by name.
- :mod:`.service` is the planning service: parse once, plan and replan from new states.
"""
