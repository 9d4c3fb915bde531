/* The registry of temporaries and the cleanup on SIGINT, SIGTERM, SIGHUP (temps.h says the design).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#define _GNU_SOURCE   /* renameat2 */
#include "common/temps.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <stdio.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>


typedef struct temp_entry {
    char *path;
    bool tree;
} temp_entry;

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static temp_entry *temps;
static size_t ntemps, captemps;
static pid_t *children;
static size_t nchildren, capchildren;
static sigset_t caught;        /* the signals the cleanup thread waits for */
static sigset_t child_mask;    /* the mask main had before cli_temp_init: what children get */
static pthread_t cleaner;
static bool started;

static const int handled[] = {SIGINT, SIGTERM, SIGHUP};

/* Room for n elements of size in *a (capacity *cap, doubled); 0, or -1 when out of memory. */
static int grow(void **a, size_t *cap, size_t n, size_t size)
{
    if (n <= *cap)
        return 0;
    size_t c = *cap ? *cap * 2 : 8;
    void *p = realloc(*a, c * size);
    if (!p)
        return -1;
    *a = p;
    *cap = c;
    return 0;
}

void cli_temp_lock(void)
{
    pthread_mutex_lock(&lock);
}

void cli_temp_unlock(void)
{
    pthread_mutex_unlock(&lock);
}

void cli_child_lock(void)
{
    pthread_mutex_lock(&lock);
}

void cli_child_unlock(void)
{
    pthread_mutex_unlock(&lock);
}

/* Add path to the registry (lock held); 0, or -1 when out of memory. */
static int add_locked(const char *path, bool tree)
{
    char *copy = malloc(strlen(path) + 1);
    if (!copy || grow((void **)&temps, &captemps, ntemps + 1, sizeof *temps) != 0) {
        free(copy);
        errno = ENOMEM;
        return -1;
    }
    strcpy(copy, path);
    temps[ntemps++] = (temp_entry){copy, tree};
    return 0;
}

static void forget_locked(const char *path)
{
    for (size_t i = ntemps; i-- > 0;)
        if (strcmp(temps[i].path, path) == 0) {
            free(temps[i].path);
            temps[i] = temps[--ntemps];
            return;
        }
}

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)ftw;
    if (flag == FTW_DP)
        rmdir(path);
    else
        unlink(path);
    return 0;   /* go on: remove as much as can be removed */
}

/* Remove a tree (never following symbolic links). Other threads may still be writing into it
 * while the cleanup runs: walk again while the folder is there, a bounded number of times. */
static void remove_tree(const char *path)
{
    struct stat st;
    for (int i = 0; i < 50 && lstat(path, &st) == 0; i++) {
        if (!S_ISDIR(st.st_mode)) {
            unlink(path);
            continue;
        }
        nftw(path, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
    }
}

static void remove_locked(const temp_entry *e)
{
    if (e->tree)
        remove_tree(e->path);
    else
        unlink(e->path);
}

int cli_temp_mkstemp(char *tmpl)
{
    cli_temp_lock();
    int fd = mkstemp(tmpl);
    if (fd >= 0 && add_locked(tmpl, false) != 0) {
        close(fd);
        unlink(tmpl);
        fd = -1;
    }
    cli_temp_unlock();
    return fd;
}

/* The process's umask (read once: umask() can only be read by setting it). */
static mode_t current_umask(void)
{
    static mode_t mask;
    static bool known;
    if (!known) {
        mask = umask(0);
        umask(mask);
        known = true;
    }
    return mask;
}

char *cli_temp_mkdtemp(char *tmpl)
{
    cli_temp_lock();
    char *dir = mkdtemp(tmpl);
    /* mkdtemp makes the folder 0700; the output folder gets the mode mkdir would give it */
    if (dir && (chmod(tmpl, 0777 & ~current_umask()) != 0 || add_locked(tmpl, true) != 0)) {
        int saved = errno;
        rmdir(tmpl);
        errno = saved;
        dir = NULL;
    }
    cli_temp_unlock();
    return dir;
}

int cli_temp_add_tree(const char *path)
{
    cli_temp_lock();
    int rc = add_locked(path, true);
    cli_temp_unlock();
    return rc;
}

int cli_temp_rename(const char *tmp, const char *final)
{
    cli_temp_lock();
    int rc = rename(tmp, final);
    int saved = errno;
    if (rc == 0)
        forget_locked(tmp);
    cli_temp_unlock();
    errno = saved;
    return rc;
}

int cli_temp_rename_all(size_t n, const char *const tmp[], const char *const final[], size_t *failed)
{
    cli_temp_lock();
    int rc = 0, saved = 0;
    for (size_t i = 0; i < n; i++) {
        if (rename(tmp[i], final[i]) != 0) {
            saved = errno;
            *failed = i;
            rc = -1;
            break;
        }
        forget_locked(tmp[i]);
    }
    cli_temp_unlock();
    errno = saved;
    return rc;
}

void cli_temp_forget(const char *tmp)
{
    cli_temp_lock();
    forget_locked(tmp);
    cli_temp_unlock();
}

void cli_temp_remove(const char *tmp)
{
    cli_temp_lock();
    for (size_t i = ntemps; i-- > 0;)
        if (strcmp(temps[i].path, tmp) == 0) {
            remove_locked(&temps[i]);
            break;
        }
    forget_locked(tmp);
    cli_temp_unlock();
}

/* Swap tmp and path in one step (Linux's RENAME_EXCHANGE); 0, or -1 with errno. */
static int exchange(const char *tmp, const char *path)
{
#ifdef RENAME_EXCHANGE
    return renameat2(AT_FDCWD, tmp, AT_FDCWD, path, RENAME_EXCHANGE);
#else
    (void)tmp;
    (void)path;
    errno = EINVAL;
    return -1;
#endif
}

/* Without an atomic exchange: the old folder renamed aside (onto an empty folder made for it, so the
 * name is ours), the new one renamed in, both under the lock; the old one then deleted. */
static int replace_aside(const char *tmp, const char *path)
{
    size_t n = strlen(path) + 16;
    char *aside = malloc(n);
    if (!aside)
        return errno = ENOMEM, -1;
    snprintf(aside, n, "%s.oldXXXXXX", path);
    int rc = -1, saved = 0;
    if (cli_temp_mkdtemp(aside)) {
        cli_temp_lock();
        if (rename(path, aside) == 0) {
            rc = rename(tmp, path);
            saved = errno;
            if (rc == 0)
                forget_locked(tmp);
            else
                rename(aside, path);   /* put the old one back */
        } else {
            saved = errno;
        }
        cli_temp_unlock();
        cli_temp_remove(aside);
    } else {
        saved = errno;
    }
    free(aside);
    errno = saved;
    return rc;
}

int cli_temp_replace_dir(const char *tmp, const char *path)
{
    struct stat st;
    if (lstat(path, &st) != 0)
        return cli_temp_rename(tmp, path);
    cli_temp_lock();
    int rc = exchange(tmp, path);
    int saved = errno;
    cli_temp_unlock();
    if (rc == 0) {
        cli_temp_remove(tmp);   /* tmp, still registered, now names the old folder */
        return 0;
    }
    if (saved != EINVAL && saved != ENOSYS && saved != ENOTSUP) {
        errno = saved;
        return -1;
    }
    return replace_aside(tmp, path);
}

void cli_child_add(pid_t pid)
{
    if (grow((void **)&children, &capchildren, nchildren + 1, sizeof *children) == 0)
        children[nchildren++] = pid;
}

void cli_child_sigmask(void)
{
    sigprocmask(SIG_SETMASK, &child_mask, NULL);
}

int cli_child_spawnattr(posix_spawnattr_t *attr)
{
    if (posix_spawnattr_init(attr) != 0)
        return -1;
    if (posix_spawnattr_setsigmask(attr, &child_mask) != 0 ||
        posix_spawnattr_setflags(attr, POSIX_SPAWN_SETSIGMASK) != 0) {
        posix_spawnattr_destroy(attr);
        return -1;
    }
    return 0;
}

int cli_child_wait(pid_t pid, int *status)
{
    siginfo_t info;
    /* WNOWAIT: the child stays a zombie, so its pid cannot be reused while it is still registered */
    while (waitid(P_PID, (id_t)pid, &info, WEXITED | WNOWAIT) != 0)
        if (errno != EINTR)
            return -1;
    cli_child_lock();
    for (size_t i = 0; i < nchildren; i++)
        if (children[i] == pid) {
            children[i] = children[--nchildren];
            break;
        }
    pid_t got;
    while ((got = waitpid(pid, status, 0)) < 0 && errno == EINTR)
        ;
    cli_child_unlock();
    return got == pid ? 0 : -1;
}

/* 1 when child pid has ended (left unreaped). */
static int child_ended(pid_t pid)
{
    siginfo_t info;
    info.si_pid = 0;
    if (waitid(P_PID, (id_t)pid, &info, WEXITED | WNOHANG | WNOWAIT) != 0)
        return 1;   /* gone (or not ours): nothing to wait for */
    return info.si_pid == pid;
}

/* SIGTERM every child, wait up to 3 s for them all, then SIGKILL those still there. */
static void stop_children(void)
{
    for (size_t i = 0; i < nchildren; i++)
        kill(children[i], SIGTERM);
    struct timespec step = {0, 10 * 1000 * 1000};
    for (int t = 0; t < 300; t++) {
        size_t alive = 0;
        for (size_t i = 0; i < nchildren; i++)
            alive += !child_ended(children[i]);
        if (!alive)
            return;
        nanosleep(&step, NULL);
    }
    for (size_t i = 0; i < nchildren; i++)
        if (!child_ended(children[i])) {
            kill(children[i], SIGKILL);
            while (!child_ended(children[i]))
                nanosleep(&step, NULL);
        }
}

static void say(const char *s)
{
    ssize_t ignored = write(STDERR_FILENO, s, strlen(s));
    (void)ignored;
}

/* The normal exit's request to the waiting thread: a real-time signal sent to that thread alone
 * (pthread_kill; sigwaitinfo tells it from the same signal sent by another process, which is
 * ignored: the kernel sets si_pid to the sender's, and a process may not forge a non-negative
 * si_code for another). Not a cancellation: pthread_cancel unwinds the thread with libgcc_s,
 * which glibc opens for it (dlopen and the unwind were about a fifth of `fuzzyface --version`'s
 * CPU time); it remains the fallback when the signal is not taken within a second. SIGRTMAX - 1:
 * valgrind keeps SIGRTMAX for itself. */
#define STOP_SIGNAL (SIGRTMAX - 1)

static void *cleanup_thread(void *unused)
{
    (void)unused;
    int sig;
    for (;;) {
        siginfo_t info;
        sig = sigwaitinfo(&caught, &info);   /* -1: interrupted, wait again */
        if (sig == STOP_SIGNAL) {
            if (info.si_pid == getpid() && (info.si_code == SI_TKILL || info.si_code == SI_USER))
                return NULL;
        } else if (sig > 0) {
            break;
        }
    }
    pthread_setcancelstate(PTHREAD_CANCEL_DISABLE, NULL);   /* the fallback's cancellation waits */
    pthread_mutex_lock(&lock);   /* for good: _exit follows */
    stop_children();
    for (size_t i = 0; i < nchildren; i++)   /* reap them: we are their parent until _exit */
        waitpid(children[i], NULL, WNOHANG);
    for (size_t i = 0; i < ntemps; i++)
        remove_locked(&temps[i]);
    say(sig == SIGINT ? "fuzzyface: interrupted (SIGINT); temporary files removed\n"
        : sig == SIGTERM ? "fuzzyface: terminated (SIGTERM); temporary files removed\n"
                         : "fuzzyface: hung up (SIGHUP); temporary files removed\n");
    _exit(128 + sig);
}

/* At a normal exit: stop the waiting thread and free the registry. A cleanup already under way
 * never returns, and has disabled cancellation: the join then waits for its _exit. */
static void stop_cleaner(void)
{
    if (!started)
        return;
    struct timespec deadline;
    clock_gettime(CLOCK_REALTIME, &deadline);
    deadline.tv_sec += 1;
    if (pthread_kill(cleaner, STOP_SIGNAL) != 0 || pthread_timedjoin_np(cleaner, NULL, &deadline) != 0) {
        pthread_cancel(cleaner);   /* the signal not taken (a tool keeping it): sigwaitinfo is a cancellation point */
        pthread_join(cleaner, NULL);
    }
    started = false;
    for (size_t i = 0; i < ntemps; i++)
        free(temps[i].path);
    free(temps);
    free(children);
    temps = NULL;
    children = NULL;
    ntemps = captemps = nchildren = capchildren = 0;
}

int cli_temp_init(void)
{
    if (started)
        return 0;
    current_umask();   /* read while there is one thread */
    sigemptyset(&caught);
    sigaddset(&caught, STOP_SIGNAL);
    for (size_t i = 0; i < sizeof handled / sizeof handled[0]; i++) {
        struct sigaction sa;
        if (sigaction(handled[i], NULL, &sa) == 0 && sa.sa_handler != SIG_IGN)
            sigaddset(&caught, handled[i]);
    }
    if (pthread_sigmask(SIG_BLOCK, &caught, &child_mask) != 0)
        return -1;
    if (pthread_create(&cleaner, NULL, cleanup_thread, NULL) != 0) {
        pthread_sigmask(SIG_SETMASK, &child_mask, NULL);
        return -1;
    }
    started = true;
    atexit(stop_cleaner);
    return 0;
}
