/* tso_decode.h: a video decoded frame by frame into RGBA (top-down rows) by the ffmpeg tool, for
 * comparisons. ffprobe ($TAXISIM_FFPROBE or PATH) gives the size; ffmpeg ($TAXISIM_FFMPEG or PATH)
 * streams the frames through a pipe, so a video is never held in memory. */
#ifndef TSO_DECODE_H
#define TSO_DECODE_H

#include <stddef.h>
#include <stdint.h>

typedef struct tso_decoder tso_decoder;

tso_decoder *tso_decode_open(const char *path, int *width, int *height, char *err, size_t cap);

/* Reads the next frame (width*height*4 bytes). Returns 1, 0 at the end, -1 on a short frame. */
int tso_decode_next(tso_decoder *d, uint8_t *rgba);

/* Ends ffmpeg and frees d. Returns 0, or -1 if ffmpeg failed, with its message in err. */
int tso_decode_close(tso_decoder *d, char *err, size_t cap);

#endif
