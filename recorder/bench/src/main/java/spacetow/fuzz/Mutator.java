package spacetow.fuzz;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.SplittableRandom;

/**
 * Seeded mutations of a valid input: one to four edits drawn from byte-level damage (replaced,
 * flipped, overwritten, inserted, deleted, duplicated or truncated bytes, little-endian boundary
 * integers where a length might be) and, for text formats, token-level edits (a number swapped
 * for a boundary value, a syntax character inserted, a line deleted or repeated, a word moved).
 * The same seed always gives the same mutation, so a failing case can be re-run alone.
 */
final class Mutator {
    /** Integers that break length and count arithmetic: zero, -1, sign boundaries, huge. */
    private static final long[] BOUNDARY_INTEGERS = {0, 1, -1, 0x7F, 0xFF, 0x7FFF, 0xFFFF, 0x7FFFFFFFL, 0x80000000L,
        0xFFFFFFFFL, Long.MAX_VALUE, Long.MIN_VALUE, 1L << 40};
    private static final String[] BOUNDARY_NUMBERS = {"0", "-0", "-1", "1e309", "-1e309", "NaN", "Infinity", "1e-320",
        "99999999999999999999", "2147483648", "-2147483649", "1.5", "0x10", "1e", "--1", "10000001", "50000001"};
    private static final String SYNTAX = "{}[]\",:#+-. \t\r\n\\\u0000\u00e9";
    private static final int MAX_EDITS = 4;

    private final byte[] base;
    private final boolean text;

    /** @param text whether token-level edits apply too (level files, input scripts) */
    Mutator(byte[] base, boolean text) {
        this.base = base.clone();
        this.text = text;
    }

    /** The mutation for {@code seed}. */
    byte[] mutate(long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        byte[] data = base;
        int edits = 1 + random.nextInt(MAX_EDITS);
        for (int i = 0; i < edits; i++) {
            data = text && random.nextBoolean() ? textEdit(data, random) : byteEdit(data, random);
        }
        return data;
    }

    private static byte[] byteEdit(byte[] data, SplittableRandom random) {
        if (data.length == 0) {
            return new byte[] {(byte) random.nextInt(256)};
        }
        byte[] d = data.clone();
        int at = random.nextInt(d.length);
        switch (random.nextInt(8)) {
            case 0 -> d[at] = (byte) random.nextInt(256);
            case 1 -> d[at] ^= (byte) (1 << random.nextInt(8));
            case 2 -> {
                int run = 1 + random.nextInt(16);
                for (int j = at; j < Math.min(d.length, at + run); j++) {
                    d[j] = (byte) (random.nextBoolean() ? 0xFF : random.nextInt(256));
                }
            }
            case 3 -> {
                byte[] inserted = new byte[1 + random.nextInt(8)];
                for (int j = 0; j < inserted.length; j++) {
                    inserted[j] = (byte) random.nextInt(256);
                }
                return splice(d, at, 0, inserted);
            }
            case 4 -> {
                return splice(d, at, Math.min(d.length - at, 1 + random.nextInt(16)), new byte[0]);
            }
            case 5 -> {
                int from = random.nextInt(d.length);
                int length = Math.min(d.length - from, 1 + random.nextInt(64));
                return splice(d, at, 0, Arrays.copyOfRange(d, from, from + length));
            }
            case 6 -> {
                return Arrays.copyOf(d, at);
            }
            default -> {
                long value = BOUNDARY_INTEGERS[random.nextInt(BOUNDARY_INTEGERS.length)];
                int width = 1 << random.nextInt(4);
                for (int j = 0; j < width && at + j < d.length; j++) {
                    d[at + j] = (byte) (value >>> (8 * j));
                }
            }
        }
        return d;
    }

    private static byte[] textEdit(byte[] data, SplittableRandom random) {
        String s = new String(data, StandardCharsets.UTF_8);
        if (s.isEmpty()) {
            return SYNTAX.substring(0, 1).getBytes(StandardCharsets.UTF_8);
        }
        int at = random.nextInt(s.length());
        String result = switch (random.nextInt(4)) {
            case 0 -> replaceNumber(s, at, BOUNDARY_NUMBERS[random.nextInt(BOUNDARY_NUMBERS.length)]);
            case 1 -> s.substring(0, at) + SYNTAX.charAt(random.nextInt(SYNTAX.length())) + s.substring(at);
            case 2 -> editLine(s, at, random.nextBoolean());
            default -> moveWord(s, at, random.nextInt(s.length()));
        };
        return result.getBytes(StandardCharsets.UTF_8);
    }

    /** The number token at or after {@code at} replaced by {@code value} (or {@code value} inserted when none). */
    private static String replaceNumber(String s, int at, String value) {
        int start = at;
        while (start < s.length() && !isNumberChar(s.charAt(start))) {
            start++;
        }
        int end = start;
        while (end < s.length() && isNumberChar(s.charAt(end))) {
            end++;
        }
        return s.substring(0, start) + value + s.substring(end);
    }

    private static boolean isNumberChar(char c) {
        return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == 'e' || c == 'E';
    }

    /** The line holding {@code at} deleted, or written twice. */
    private static String editLine(String s, int at, boolean delete) {
        int start = s.lastIndexOf('\n', at) + 1;
        int end = s.indexOf('\n', at);
        end = end < 0 ? s.length() : end + 1;
        return delete ? s.substring(0, start) + s.substring(end) : s.substring(0, end) + s.substring(start, end) + s.substring(end);
    }

    /** The word at {@code from} copied in at {@code to}. */
    private static String moveWord(String s, int from, int to) {
        int start = from;
        while (start > 0 && Character.isLetterOrDigit(s.charAt(start - 1))) {
            start--;
        }
        int end = from;
        while (end < s.length() && Character.isLetterOrDigit(s.charAt(end))) {
            end++;
        }
        return s.substring(0, to) + s.substring(start, end) + s.substring(to);
    }

    private static byte[] splice(byte[] d, int at, int remove, byte[] insert) {
        byte[] out = new byte[d.length - remove + insert.length];
        System.arraycopy(d, 0, out, 0, at);
        System.arraycopy(insert, 0, out, at, insert.length);
        System.arraycopy(d, at + remove, out, at + insert.length, d.length - at - remove);
        return out;
    }
}
