"""Resource limits: defaults that allow every example, raised with --max-* options."""
from __future__ import annotations

from .lazy_classes import record


@record(frozen=True)
class Limits:
    """The limits of one compile: a scene going past one is refused at its line."""

    max_instances: int = 10_000_000     # primitives after expansion (instance sets counted whole)
    max_calls: int = 250_000            # template and user function calls while expanding
    max_depth: int = 64                 # nesting of template calls (recursion depth)
    max_expr_chars: int = 4000          # characters in one expression
    max_output_bytes: int = 2 * 1024 ** 3
    max_file_bytes: int = 16 * 1024 * 1024
    max_loop_objects: int = 500_000     # from generators expanded one member at a time
    max_triangles: int = 20_000_000     # in one mesh output (estimated before meshing)
    max_values: int = 4_000_000         # values written in the scene file
    max_alias_values: int = 1_000_000   # values repeated by YAML aliases
    max_function_depth: int = 100       # nesting of user function calls (recursion depth)
    max_string_length: int = 1_000_000  # characters in a string an expression makes
    max_list_length: int = 1_000_000    # items in a list range(), a comprehension, concat make
    # Folders besides the scene's own tree that its files (imports) may be read from.
    include_paths: tuple = ()
