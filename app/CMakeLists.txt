# app: see the folder's files
