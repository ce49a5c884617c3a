name: bad_event
events:
  - { at: 1.0 }
