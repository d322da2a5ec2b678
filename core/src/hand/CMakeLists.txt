# core/hand: sources of this module, added to chromocap_core.
