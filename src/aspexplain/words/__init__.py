"""Words: the links and decisions as sentences a person reads.

Takes an `Explanation` (explanation.py) and its `Task`. Gives each step's paragraph
(verbalize.py: D-links first, with "earlier"), a summary (summary.py), answers to "why this
step?" (why.py, with counterfactual.py's "had ... not held" and chains.py's goal chains),
worded by a lexicon (lexicon.py, lexicon.toml) or by the default wording of the names
(naming.py); scaffold.py writes a starter lexicon.

Public surface: verbalize.explanations, verbalize.causal_explanations, summary.summarize,
lexicon.Lexicon, lexicon.load_lexicon, scaffold.starter_lexicon, why.answer,
why.demander_witnesses.
"""
