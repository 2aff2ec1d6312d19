"""The tools built on the library: validation, reports, previews, STEP workflows, the demo and the command.

Nothing below this layer (``polarcad.core``, ``polarcad.occt``, the adapters) imports it.
"""
