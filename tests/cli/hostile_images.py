# Hostile images for test_hostile.sh: python3 hostile_images.py KIND OUT
import struct, sys, zlib
kind, out = sys.argv[1], sys.argv[2]
def chunk(t, d):
    return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
def write_pdf(objs):  # the objects numbered from 1, the first the catalogue, and their xref table
    pdf, offs = b'%PDF-1.4\n', []
    for i, o in enumerate(objs):
        offs.append(len(pdf))
        pdf += b'%d 0 obj\n' % (i + 1) + o + b'\nendobj\n'
    x = len(pdf)
    pdf += b'xref\n0 %d\n0000000000 65535 f \n' % (len(objs) + 1) + b''.join(b'%010d 00000 n \n' % o for o in offs)
    pdf += b'trailer\n<< /Size %d /Root 1 0 R >>\nstartxref\n%d\n%%%%EOF\n' % (len(objs) + 1, x)
    open(out, 'wb').write(pdf)
if kind == 'png-big':  # 12000 x 12000 grey, about 100 KB
    w = h = 12000
    c = zlib.compressobj(9)
    row = b'\0' * (w + 1)
    idat = b''.join(c.compress(row) for _ in range(h)) + c.flush()
    data = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 0, 0, 0, 0)) + chunk(b'IDAT', idat) + chunk(b'IEND', b'')
    open(out, 'wb').write(data)
elif kind in ('png-crc', 'png-truncated'):  # a 4 x 4 grey PNG, its IDAT checksum wrong or the file cut short
    c = zlib.compress(b'\0\x80\x80\x80\x80' * 4)
    idat = chunk(b'IDAT', c)
    if kind == 'png-crc':
        idat = idat[:-1] + bytes([idat[-1] ^ 0xff])
    data = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 4, 4, 8, 0, 0, 0, 0)) + idat + chunk(b'IEND', b'')
    if kind == 'png-truncated':
        data = data[:len(data) - 20]
    open(out, 'wb').write(data)
elif kind == 'pdf-no-pages':
    write_pdf([b'<< /Type /Catalog /Pages 2 0 R >>', b'<< /Type /Pages /Kids [] /Count 0 >>'])
elif kind.startswith('pdf-'):  # a one-page PDF W pt wide, 100 pt high, with a box of grey G
    w, g = kind.split('-')[1:3]
    content = f'{g} g 10 10 80 80 re f'.encode()
    write_pdf([b'<< /Type /Catalog /Pages 2 0 R >>', b'<< /Type /Pages /Kids [3 0 R] /Count 1 >>',
               f'<< /Type /Page /Parent 2 0 R /MediaBox [0 0 {w} 100] /Contents 4 0 R >>'.encode(),
               b'<< /Length %d >>\nstream\n' % len(content) + content + b'\nendstream'])
