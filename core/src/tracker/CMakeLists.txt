# core/tracker: sources of this module, added to chromocap_core.
