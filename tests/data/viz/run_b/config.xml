<evolution/>
