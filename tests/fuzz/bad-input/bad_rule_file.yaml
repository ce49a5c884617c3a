name: bad_rule_file
rules_files: [bad.g]
