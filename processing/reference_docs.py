"""docs/algorithms.md: one section per algorithm (its help parts and its parameters), the page each
algorithm's ``helpUrl`` points at.  Written by ``scripts/make_algorithm_docs.py``; a test keeps it current."""

from qgis.core import QgsProcessingParameterDefinition, QgsProcessingParameterEnum

HEADER = ("# Processing algorithms\n\n"
          "Every PedNav algorithm, as its help shows it in QGIS (each algorithm's help button opens its section "
          "here), with its parameters: name for `qgis_process` and `processing.run`, label in the dialog, type, "
          "default.  Written by `scripts/make_algorithm_docs.py` from the provider; do not edit by hand.\n")


def _markdown(text):
    return text.replace("<", "\\<").replace("|", "\\|")


def render_markdown_help(parts):
    """Help parts (:meth:`PedNavAlgorithm.help_parts`) as Markdown: a level-3 heading each, items as a list."""
    return "\n\n".join(f"### {heading}\n\n" + "\n".join(f"- {_markdown(item)}" if is_list else _markdown(item)
                                                        for item in items)
                       for heading, items, is_list in parts)


def _default(definition):
    value = definition.defaultValue()
    if isinstance(definition, QgsProcessingParameterEnum) and isinstance(value, int):
        options = definition.options()
        return options[value] if 0 <= value < len(options) else str(value)
    if value is None or value == "":
        return ""
    return _markdown(str(value))


def _flags(definition):
    flags = definition.flags()
    words = [w for w, f in (("optional", QgsProcessingParameterDefinition.FlagOptional),
                            ("advanced", QgsProcessingParameterDefinition.FlagAdvanced)) if flags & f]
    return ", ".join(words)


def algorithm_section(alg):
    """The Markdown section of one algorithm: an anchor named by its id, the help parts, the parameters."""
    rows = [f"| `{d.name()}` | {_markdown(d.description())} | {d.type()} | {_default(d)} | {_flags(d)} |"
            for d in alg.parameterDefinitions() if not d.flags() & QgsProcessingParameterDefinition.FlagHidden]
    return "\n".join([f'<a id="{alg.name()}"></a>', "", f"## {alg.displayName()} (`{alg.id()}`)", "",
                      render_markdown_help(alg.help_parts()), "",
                      "| parameter | label | type | default | |", "|---|---|---|---|---|", *rows, ""])


def markdown_reference(algorithms):
    """docs/algorithms.md for ``algorithms``, by group then name."""
    ordered = sorted(algorithms, key=lambda a: (a.group(), a.displayName()))
    return HEADER + "\n" + "\n".join(algorithm_section(a) for a in ordered)
