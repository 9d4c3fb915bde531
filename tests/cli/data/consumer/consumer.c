/* Uses the installed library: the resemblance of two trapezoids and a FAP lookup. */
#include <stdio.h>
#include <fuzzyface/fuzzyface.h>

int main(void)
{
    fface_set a, b;
    if (fface_set_trapezoid(&a, 0, 1, 2, 3, 1, NULL) || fface_set_trapezoid(&b, 2, 3, 4, 5, 1, NULL))
        return 1;
    printf("%s %.6f %s\n", FFACE_VERSION_STRING, fface_resemblance(&a, &b), fface_fap_by_number(48)->name);
    return 0;
}
