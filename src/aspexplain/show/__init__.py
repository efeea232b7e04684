"""Showing: an explanation as text, JSON, plan-explainer JSON, Graphviz DOT or an HTML report.

Takes an `Explanation` and its words. Gives the text the commands print: render.py (text,
JSON, plan-explainer JSON, streamed by jsontext.py), dot.py (a Graphviz graph), report.py (a
self-contained HTML page from templates/, with timeline.py's SVG), pictures.py (the arcs both
pictures share), progress.py (the progress bar on standard error).

Public surface: render.to_text, render.to_json, dot.to_dot, report.to_html, progress.Progress.
"""
