name: bad_fact
facts:
  - "(conv KOMO"
