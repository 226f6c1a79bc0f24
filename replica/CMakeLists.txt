# replica: see the folder's files
