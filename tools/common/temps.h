/* Interruption: the registry of the temporaries a run made (files, folders, child processes) and
 * what SIGINT, SIGTERM and SIGHUP do with it. SPDX-License-Identifier: GPL-3.0-or-later
 *
 * Design. cli_temp_init (first thing in main, before any other thread exists) blocks the three
 * signals in the calling thread, so in every thread made afterwards (OpenMP's pool inherits the
 * mask), and starts one thread that waits for them with sigwaitinfo (a normal exit stops it with a
 * signal of its own, SIGRTMAX - 1 sent to that thread; the same signal from another process is
 * ignored). The cleanup therefore runs in an ordinary thread, not in a signal handler: it may walk
 * and remove a folder tree (nftw), which a handler could not do safely. On a signal it takes the
 * registry's lock for good (no temporary can be
 * made, renamed into place or forgotten after that), sends SIGTERM to the registered children and
 * waits up to 3 s for each (then SIGKILL), removes the registered files and folders, and ends the
 * process with _exit(128 + signal): 130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP.
 *
 * Every temporary is created and registered, and renamed into place and forgotten, under the same
 * lock, so the cleanup sees each one either registered or not yet made / already final: nothing is
 * left behind and a finished output is never removed. Children are started under the lock too (no
 * window between fork and registration) with the signals unblocked in them (cli_child_sigmask), and
 * reaped through cli_child_wait. A signal the program inherited as ignored (nohup, a background job
 * of a non-interactive shell) stays ignored. */
#ifndef FFACE_TOOLS_TEMPS_H
#define FFACE_TOOLS_TEMPS_H

#include <signal.h>
#include <spawn.h>
#include <stdbool.h>
#include <sys/types.h>

/* Start the cleanup thread; call once, from main, before any other thread. Returns 0, or -1 when the
 * thread cannot be made (the signals then keep their default action). */
int cli_temp_init(void);

/* mkstemp(tmpl) and register the file; the descriptor, or -1 (errno set). */
int cli_temp_mkstemp(char *tmpl);
/* mkdtemp(tmpl), given the mode mkdir(tmpl, 0777) would (the umask applies), and register the folder
 * (removed as a whole tree); tmpl, or NULL (errno set). */
char *cli_temp_mkdtemp(char *tmpl);
/* Register an existing path as a temporary tree (a folder moved aside, to be deleted). */
int cli_temp_add_tree(const char *path);
/* rename(tmp, final) and forget tmp, atomically with respect to the cleanup; rename's result. */
int cli_temp_rename(const char *tmp, const char *final);
/* Replace the folder path (when it exists) by the registered temporary folder tmp, so that path
 * names at every moment either the complete old folder or the complete new one, even under SIGKILL:
 * one atomic exchange of the two names (renameat2 RENAME_EXCHANGE), or, where the file system
 * cannot, the old one renamed aside and the new one renamed in under the registry's lock. Then the
 * old folder is deleted (registered meanwhile, so an interruption still deletes it). 0, or -1 (errno
 * set; nothing changed). The caller checked that path may be replaced. */
int cli_temp_replace_dir(const char *tmp, const char *path);
/* rename(tmp[i], final[i]) for each i in order, all under the lock (an interruption comes before
 * the first or after the last); stops at the first failure, its index in *failed. 0, or -1 (errno). */
int cli_temp_rename_all(size_t n, const char *const tmp[], const char *const final[], size_t *failed);
/* Forget tmp (after the caller removed it, or to keep it); harmless when not registered. */
void cli_temp_forget(const char *tmp);
/* Remove the registered temporary tmp (a file, or a folder and everything in it) and forget it. */
void cli_temp_remove(const char *tmp);

/* The registry's lock, for a sequence of renames that must not be cut by the cleanup. */
void cli_temp_lock(void);
void cli_temp_unlock(void);

/* Children: cli_child_lock(), fork or posix_spawn, cli_child_add(pid) when started, cli_child_unlock().
 * In a forked child, before exec, call cli_child_sigmask() (async-signal-safe) to unblock the
 * signals; for posix_spawn, cli_child_spawnattr sets the same mask in attr (initialised by it). */
void cli_child_lock(void);
void cli_child_add(pid_t pid);
void cli_child_unlock(void);
void cli_child_sigmask(void);
int cli_child_spawnattr(posix_spawnattr_t *attr);
/* Wait for child pid to end, then forget and reap it; its wait status in *status. 0, or -1. */
int cli_child_wait(pid_t pid, int *status);

#endif
