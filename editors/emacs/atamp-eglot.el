;;; atamp-eglot.el --- Emacs setup for atamp: atamp-mode and Eglot  -*- lexical-binding: t; -*-

;; Package-Requires: ((emacs "28.1") (eglot "1.9"))

;;; Commentary:

;; Load it from your init file, then turn Eglot on for atamp buffers:
;;
;;   (load "/path/to/editors/emacs/atamp-eglot.el")
;;   (add-hook 'atamp-mode-hook #'eglot-ensure)
;;
;; Eglot is built into Emacs 29; on Emacs 28 install it from GNU ELPA or Debian's elpa-eglot.
;; `atamp-mode' derives from `lisp-data-mode', so comments, strings, s-expression motion and
;; indentation work as in any Lisp data file; the language server adds the diagnostics.

;;; Code:

(require 'eglot)

(defgroup atamp nil
  "Editing atamp domains, problems and scenes."
  :group 'languages)

(defcustom atamp-lsp-program "atamp"
  "The atamp binary whose `lsp' subcommand serves atamp buffers.
A bare name is looked up on `exec-path'; set an absolute path for a binary elsewhere."
  :type 'string)

(defcustom atamp-book-url nil
  "Where the server should link diagnostic codes to, or nil for the server's default.
Sent as `bookUrl' in the LSP initialization options."
  :type '(choice (const :tag "Server default" nil) string))

;; Keywords such as `:action' and variables such as `?b' are what a reader scans a domain for;
;; the rest is left to the Lisp defaults (strings and comments).
(defconst atamp-font-lock-keywords
  '(("(\\(define\\)\\_>" 1 font-lock-keyword-face)
    ("\\_<:\\(?:\\sw\\|\\s_\\)+" . font-lock-builtin-face)
    ("\\_<\\?\\(?:\\sw\\|\\s_\\)+" . font-lock-variable-name-face))
  "Highlighting for `atamp-mode' beyond comments and strings.")

;;;###autoload
(define-derived-mode atamp-mode lisp-data-mode "atamp"
  "Major mode for atamp files: PDDL extended with geometry, motion, samplers and scenes."
  (font-lock-add-keywords nil atamp-font-lock-keywords))

;; PDDL is a subset of atamp and `atamp lsp' checks it too, so PDDL files get the same mode.
;;;###autoload
(add-to-list 'auto-mode-alist '("\\.atamp\\'" . atamp-mode))
;;;###autoload
(add-to-list 'auto-mode-alist '("\\.pddl\\'" . atamp-mode))

(defun atamp-eglot-contact (&optional _interactive)
  "The command line Eglot starts for atamp buffers.
A function rather than a fixed list, so that `atamp-lsp-program' and `atamp-book-url' are
read when the server starts, not when this file was loaded."
  (append (list atamp-lsp-program "lsp")
          (when atamp-book-url
            (list :initializationOptions (list :bookUrl atamp-book-url)))))

(add-to-list 'eglot-server-programs '((atamp-mode) . atamp-eglot-contact))

(provide 'atamp-eglot)
;;; atamp-eglot.el ends here
