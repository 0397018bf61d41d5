/* crc: the stream's checksum (zlib's crc32_z, CRC-32/ISO-HDLC) against a
 * slicing-by-8 table CRC of the same polynomial, over one 64 MiB block,
 * CPU seconds of each (issue 25: is a faster CRC there to be had?).
 *   cc -O2 bench/crc.c -lz -o crc && ./crc [MiB] */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <zlib.h>

static uint32_t T[8][256];

static void
tables(void)
{
	uint32_t c;
	int i, k;

	for (i = 0; i < 256; i++) {
		c = (uint32_t)i;
		for (k = 0; k < 8; k++)
			c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
		T[0][i] = c;
	}
	for (i = 0; i < 256; i++)
		for (k = 1; k < 8; k++)
			T[k][i] = (T[k - 1][i] >> 8) ^ T[0][T[k - 1][i] & 0xff];
}

static uint32_t
crc8(uint32_t crc, const unsigned char *p, size_t n)
{
	crc = ~crc;
	for (; n >= 8; n -= 8, p += 8) {
		uint32_t a = crc ^ ((uint32_t)p[0] | (uint32_t)p[1] << 8 |
		    (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24);
		uint32_t b = (uint32_t)p[4] | (uint32_t)p[5] << 8 |
		    (uint32_t)p[6] << 16 | (uint32_t)p[7] << 24;
		crc = T[7][a & 0xff] ^ T[6][a >> 8 & 0xff] ^ T[5][a >> 16 & 0xff] ^
		    T[4][a >> 24] ^ T[3][b & 0xff] ^ T[2][b >> 8 & 0xff] ^
		    T[1][b >> 16 & 0xff] ^ T[0][b >> 24];
	}
	for (; n; n--)
		crc = T[0][(crc ^ *p++) & 0xff] ^ (crc >> 8);
	return ~crc;
}

int
main(int argc, char **argv)
{
	size_t mib = argc > 1 ? strtoul(argv[1], NULL, 10) : 64, n = mib << 20, i;
	unsigned char *p = malloc(n);
	uint32_t a = 0, b = 0;
	clock_t t0, t1, t2;
	int r;

	if (!p)
		return 1;
	tables();
	for (i = 0; i < n; i++)
		p[i] = (unsigned char)(i * 2654435761u >> 13);
	t0 = clock();
	for (r = 0; r < 4; r++)
		a = (uint32_t)crc32_z(0, p, n);
	t1 = clock();
	for (r = 0; r < 4; r++)
		b = crc8(0, p, n);
	t2 = clock();
	printf("bytes\tzlib_GBps\tslice8_GBps\tsame\n%zu\t%.2f\t%.2f\t%s\n", 4 * n,
	    4.0 * n / 1e9 / ((double)(t1 - t0) / CLOCKS_PER_SEC),
	    4.0 * n / 1e9 / ((double)(t2 - t1) / CLOCKS_PER_SEC), a == b ? "yes" : "NO");
	return a != b;
}
