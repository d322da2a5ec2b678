# core/lookup: sources of this module, added to chromocap_core.
