// A mask slot's channel, as the core reads a strand mask or a length map
// (fur/image/image_io.hpp, loadMaskMap): `red`, `green`, `blue`, `alpha`
// (1 where the image has none), `luminance` (Rec. 709), `strand` (the
// channels as stored), `auto` (the alpha where it is not constant 1, else
// the red). The shaders read a mask's red (a strand mask's green too), so
// a channel other than the red becomes a texture of its own, the value in
// red, green and blue.

import * as THREE from 'three';

// The values of `channel` from RGBA bytes (a decoded image: every file has
// four channels here, a grey one with r = g = b and alpha 255); `max` the
// largest of them, 0-1.
export function channelValues(rgba, channel) {
    const n = rgba.length / 4;
    let alphaVaries = false;
    for (let i = 0; i < n && !alphaVaries; ++i)
        alphaVaries = rgba[i * 4 + 3] !== 255;
    const chosen = channel === 'auto' || channel === undefined ? (alphaVaries ? 'alpha' : 'red') : channel;
    const values = new Uint8Array(n);
    let max = 0;
    for (let i = 0; i < n; ++i) {
        const [r, g, b, a] = [rgba[i * 4], rgba[i * 4 + 1], rgba[i * 4 + 2], rgba[i * 4 + 3]];
        let v;
        switch (chosen) {
        case 'green': v = g; break;
        case 'blue': v = b; break;
        case 'alpha': v = a; break;
        case 'luminance': v = Math.round(0.2126 * r + 0.7152 * g + 0.0722 * b); break;
        default: v = r; // red, strand (its mask is the red)
        }
        values[i] = v;
        max = Math.max(max, v);
    }
    return { chosen, values, max: max / 255 };
}

// The image's RGBA bytes, top row first (a browser's decoded image, drawn
// into a 2D canvas).
export function imagePixels(image) {
    const { width, height } = image;
    const canvas = typeof OffscreenCanvas !== 'undefined' ? new OffscreenCanvas(width, height)
        : Object.assign(document.createElement('canvas'), { width, height });
    const context = canvas.getContext('2d', { willReadFrequently: true });
    context.drawImage(image, 0, 0);
    return context.getImageData(0, 0, width, height).data;
}

// The slot's texture as the shaders read it, and its channel's largest
// value: the texture itself where its red is the channel (`red`,
// `strand`, or `auto` without alpha), else a texture of the channel.
export function maskTexture(texture, channel) {
    if (!texture?.image)
        return { texture, max: 1 };
    const pixels = texture.image.data ?? imagePixels(texture.image); // (a DataTexture's own bytes: RGBA)
    const { chosen, values, max } = channelValues(pixels, channel);
    if (chosen === 'red' || chosen === 'strand')
        return { texture, max };
    const rgba = new Uint8Array(values.length * 4);
    values.forEach((v, i) => rgba.set([v, v, v, 255], i * 4));
    const t = new THREE.DataTexture(rgba, texture.image.width, texture.image.height);
    t.needsUpdate = true;
    return { texture: t, max };
}
