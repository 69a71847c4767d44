%YAML:1.
   -{e:0}
-
