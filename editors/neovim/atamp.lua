-- Neovim setup for atamp: detects `.atamp` and `.pddl` files and runs `atamp lsp` for them.
--
-- Use it with `:source /path/to/atamp.lua`, `nvim -u atamp.lua`, or `dofile(...)` from your own
-- init.lua. Two optional globals, set before it is sourced, change what it starts:
--   vim.g.atamp_lsp_cmd  = { '/path/to/atamp', 'lsp' }  -- when `atamp` is not on $PATH
--   vim.g.atamp_book_url = 'https://…/book/'             -- where diagnostic codes link to
-- It needs Neovim 0.7 or later: 0.7 (Debian's) lacks `vim.lsp.start`, so there it starts and
-- reuses clients itself with `vim.lsp.start_client` and `vim.lsp.buf_attach_client`.

local lsp_cmd = vim.g.atamp_lsp_cmd or { 'atamp', 'lsp' }

-- The server takes its options from `initializationOptions`; nil sends none, so the server
-- keeps its own defaults.
local init_options = nil
if vim.g.atamp_book_url then
  init_options = { bookUrl = vim.g.atamp_book_url }
end

-- One augroup, cleared each time, so sourcing this file again replaces its autocommands
-- instead of starting a second server per buffer.
local augroup = vim.api.nvim_create_augroup('atamp', { clear = true })

-- Autocommands rather than `vim.filetype.add`: in 0.7 that table is read only when the opt-in
-- `g:do_filetype_lua` is set, while `setfiletype` works in every version.
vim.api.nvim_create_autocmd({ 'BufRead', 'BufNewFile' }, {
  group = augroup,
  pattern = '*.atamp',
  command = 'setfiletype atamp',
})
vim.api.nvim_create_autocmd({ 'BufRead', 'BufNewFile' }, {
  group = augroup,
  pattern = '*.pddl',
  command = 'setfiletype pddl',
})

-- The nearest folder above the file that holds a `.git` (a folder, or a file in a git
-- worktree), else the file's own folder: a domain and its problems then share one server.
local function find_root_dir(file_path)
  local file_dir = vim.fn.fnamemodify(file_path, ':p:h')
  local dir = file_dir
  while true do
    if vim.loop.fs_stat(dir .. '/.git') then
      return dir
    end
    local parent_dir = vim.fn.fnamemodify(dir, ':h')
    if parent_dir == dir then
      return file_dir
    end
    dir = parent_dir
  end
end

-- Neovim 0.7 only: the client started for each root folder, so that every buffer under one
-- root shares a server, as `vim.lsp.start` arranges by itself from 0.8 on. Remembered in a
-- global because a client is not among `vim.lsp.get_active_clients()` until it has finished
-- initializing, and so that sourcing this file again keeps the clients it started.
_G.atamp_client_id_by_root_dir = _G.atamp_client_id_by_root_dir or {}

local function start_or_reuse_client_0_7(config, bufnr)
  local client_id = _G.atamp_client_id_by_root_dir[config.root_dir]
  local client = client_id and vim.lsp.get_client_by_id(client_id)
  if not client or client.is_stopped() then
    client_id = vim.lsp.start_client(config)
    if not client_id then
      return -- start_client has already reported why, e.g. `atamp` not on $PATH.
    end
    _G.atamp_client_id_by_root_dir[config.root_dir] = client_id
  end
  vim.lsp.buf_attach_client(bufnr, client_id)
end

vim.api.nvim_create_autocmd('FileType', {
  group = augroup,
  pattern = { 'atamp', 'pddl' },
  callback = function(args)
    local file_path = vim.api.nvim_buf_get_name(args.buf)
    if file_path == '' then
      return -- An unnamed buffer has no file for the server to check.
    end
    local config = {
      name = 'atamp',
      cmd = lsp_cmd,
      root_dir = find_root_dir(file_path),
      init_options = init_options,
    }
    if vim.lsp.start then
      vim.lsp.start(config, { bufnr = args.buf })
    else
      start_or_reuse_client_0_7(config, args.buf)
    end
  end,
})
