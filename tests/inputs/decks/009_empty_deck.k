$ nothing
$ Malformed deck (empty_deck): a deck with no keywords.
$ expect: no \*CONTROL_TERMINATION: its ENDTIM is the end time
