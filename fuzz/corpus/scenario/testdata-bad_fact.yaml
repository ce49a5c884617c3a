name: bad_fact
facts:
  - "(on a b)"
  - "(on a b"
