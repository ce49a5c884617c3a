name: blocks_on_a_table
facts: |
  # the table and three blocks, in the original fact format
  (on a table) (on b a) (on c table)
  (clear b) (clear c)
  (block a){ size=0.05 } (block b){ size=0.05 } (block c){ size=0.04 }
goal: "(on a b)"
