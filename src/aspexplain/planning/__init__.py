"""Planning and contrast: a shortest plan for a problem (planner.py, over the actions that
reachable.py grounds), and the answers to "why not B instead?" (contrast.py)."""
