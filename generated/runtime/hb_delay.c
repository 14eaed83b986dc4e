/**
 * @file hb_delay.c
 * @brief The delay line of a sampled controller (see hb_runtime_api.h, hb_delay_*): a ring
 *        buffer on caller storage.
 *
 * Compiled as it is: the double delay line hb_delay_*; with -DHB_FLOAT=1: the float one
 * hbf_delay_* (as hb_runtime.c).  No heap, no global state, no recursion; push and read have
 * no loop, init one loop of capacity iterations.  Finiteness is tested on the bits of the
 * value (exponent all ones: infinity or NaN), a test that -ffast-math cannot remove.
 */
#include "hb_runtime.h"

#include <stddef.h>

#if (HB_MAX_DELAY_SAMPLES < 1) || (HB_MAX_DELAY_SAMPLES > 1073741824)
#error "HB_MAX_DELAY_SAMPLES must be in 1 ... 2^30"
#endif

#if defined(HB_FLOAT) && (HB_FLOAT != 0)
typedef float hb_sample;
#define HB_ID(name) hbf_##name
#else
typedef double hb_sample;
#define HB_ID(name) hb_##name
#endif

hb_status HB_ID(delay_init)(HB_ID(delay_line) *d, hb_sample *storage, int32_t capacity,
                            hb_sample initial)
{
    int32_t i;
    if ((d == NULL) || (storage == NULL) || (capacity < 1) || (capacity > HB_MAX_DELAY_SAMPLES)
        || (HB_ID(finite_bits)(initial) == 0)) {
        return HB_INVALID_ARGUMENT;
    }
    for (i = 0; i < capacity; ++i) {
        storage[i] = initial;
    }
    d->samples = storage;
    d->capacity = capacity;
    d->newest = 0;
    return HB_OK;
}

hb_status HB_ID(delay_push)(HB_ID(delay_line) *d, hb_sample x)
{
    int32_t next;
    if ((d == NULL) || (HB_ID(finite_bits)(x) == 0)) {
        return HB_INVALID_ARGUMENT;
    }
    next = d->newest + 1;
    if (next >= d->capacity) {
        next = 0;
    }
    d->samples[next] = x;
    d->newest = next;
    return HB_OK;
}

hb_status HB_ID(delay_read)(const HB_ID(delay_line) *d, int32_t age, hb_sample *out)
{
    int32_t slot;
    if ((d == NULL) || (out == NULL) || (age < 0) || (age >= d->capacity)) {
        return HB_INVALID_ARGUMENT;
    }
    slot = d->newest - age; /* no overflow: 0 <= newest < capacity, 0 <= age < capacity */
    if (slot < 0) {
        slot += d->capacity;
    }
    *out = d->samples[slot];
    return HB_OK;
}
