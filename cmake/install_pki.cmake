# Secure by default (docs/security.md): the install carries make-pki.sh and runs it, so an
# installed `despin run --mode distributed` finds its PKI at <prefix>/etc/despin/pki
# (common/security/default_pki.hpp). Included after the services so that the installed
# despin binary (which writes governance and permissions from the topology) exists.
# Idempotent: a reinstall keeps the CA and the identities. Keys 0600 in 0700 folders.
install(PROGRAMS deploy/security/make-pki.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/despin/security)
install(CODE "
  set(_p \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}\")
  execute_process(COMMAND \"\${_p}/${CMAKE_INSTALL_DATADIR}/despin/security/make-pki.sh\"
                          --despin \"\${_p}/${CMAKE_INSTALL_BINDIR}/despin\" --out \"\${_p}/etc/despin/pki\"
                  OUTPUT_QUIET RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR \"make-pki.sh failed (\${_rc}): no default PKI at \${_p}/etc/despin/pki\")
  endif()
  message(STATUS \"Installing (DDS Security PKI, make-pki.sh): \${_p}/etc/despin/pki\")")
